// Ray-casting throughput on the maze (assets/plans/maze.dxf extruded with 3 m
// walls, floor and ceiling): the depth camera's 16-wide packets against
// rtcIntersect1M streams and single rtcIntersect1 rays on the same 640 x 480
// rays, landmark-style occlusion queries, and OctoMap castRay through a 0.1 m
// OcTree of the same world. Single-threaded (one core); the rate counters are
// per CPU second. Results: bench/results/render.md.

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "fpx/floorplan/extrude.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/render/depth_camera.hpp"
#include "fpx/render/scene.hpp"

namespace {

using fpx::geometry::SE3;
using fpx::render::CastMethod;
using fpx::render::CastOptions;
using fpx::render::DepthCamera;
using fpx::render::Hit;
using fpx::render::Ray;
using fpx::render::Scene;

constexpr int kPoses = 16;           // camera poses cycled through
constexpr int kOctoMapStride = 16;   // OctoMap casts every 16th ray of an image
constexpr double kResolution = 0.1;  // OcTree voxel size [m]

struct World {
  fpx::geometry::TriangleMesh mesh;
  std::unique_ptr<Scene> scene;      // default SceneConfig
  std::unique_ptr<Scene> reference;  // robust, unsplit: the exact input triangles, watertight
  DepthCamera camera;
  std::vector<SE3> poses;                      // T_W_C
  std::vector<std::vector<Ray>> rays;          // per pose, 4x4 tile order, unit directions
  std::vector<fpx::render::Segment> segments;  // random free point pairs
  std::unique_ptr<octomap::OcTree> octree;
};

// Rays of one image in the camera's own order (row of 4x4 tiles), unit
// direction and t_max = max_range |d_C| so that they stop where the camera's
// z-depth cut stops.
std::vector<Ray> image_rays(const DepthCamera& camera, const SE3& T_W_C) {
  const Eigen::Matrix3f R = T_W_C.rotation_matrix().cast<float>();
  const int w = camera.config().width, h = camera.config().height;
  std::vector<Ray> rays;
  rays.reserve(std::size_t(w) * std::size_t(h));
  for (int v0 = 0; v0 < h; v0 += 4)
    for (int u0 = 0; u0 < w; u0 += 4)
      for (int j = 0; j < 16; ++j) {
        const Eigen::Vector3f d = camera.pixel_direction(u0 + (j & 3), v0 + (j >> 2));
        Ray r;
        r.origin = T_W_C.translation.cast<float>();
        r.direction = (R * d).normalized();
        r.t_max = float(camera.config().max_range_m) * d.norm();
        rays.push_back(r);
      }
  return rays;
}

// Occupied voxels of the mesh surface: each triangle sampled on a lattice of
// spacing res / 4 in its barycentric coordinates, one occupied update per
// distinct key.
std::unique_ptr<octomap::OcTree> voxelize(const fpx::geometry::TriangleMesh& mesh, double res) {
  auto tree = std::make_unique<octomap::OcTree>(res);
  octomap::KeySet keys;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[std::size_t(t[0])],
                          b = mesh.vertices[std::size_t(t[1])],
                          c = mesh.vertices[std::size_t(t[2])];
    const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const int n = std::max(1, int(std::ceil(longest / (0.25 * res))));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        octomap::OcTreeKey key;
        if (tree->coordToKeyChecked(octomap::point3d(float(p.x()), float(p.y()), float(p.z())),
                                    key))
          keys.insert(key);
      }
  }
  for (const octomap::OcTreeKey& key : keys) tree->updateNode(key, true, true);
  tree->updateInnerOccupancy();
  return tree;
}

World make_world() {
  World out;
  const auto plan =
      fpx::floorplan::import_plan(std::string(FPX_SOURCE_DIR) + "/assets/plans/maze.dxf");
  fpx::floorplan::ExtrudeConfig extrude;
  extrude.wall_height_m = 3.0;
  out.mesh = fpx::floorplan::extrude(plan, extrude);
  out.scene = std::make_unique<Scene>(out.mesh);
  fpx::render::SceneConfig reference;
  reference.robust = true;
  reference.max_edge_m = 0.0;
  out.reference = std::make_unique<Scene>(out.mesh, reference);
  const Eigen::AlignedBox2d box = fpx::floorplan::summarize(plan).bbox;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()),
      uy(box.min().y(), box.max().y()), yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Eigen::Vector3d> free_points;
  while (free_points.size() < 2000) {
    const fpx::geometry::Point2 p(ux(rng), uy(rng));
    if (fpx::geometry::contains(plan.free, p)) free_points.emplace_back(p.x(), p.y(), 1.5);
  }
  for (int i = 0; i < kPoses; ++i) {
    const SE3 T_W_B(Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ())),
                    free_points[std::size_t(i)]);
    out.poses.push_back(T_W_B * out.camera.config().T_B_C);
    out.rays.push_back(image_rays(out.camera, out.poses.back()));
  }
  for (std::size_t i = 0; i + 1 < free_points.size(); i += 2)
    out.segments.push_back({free_points[i].cast<float>(), free_points[i + 1].cast<float>()});
  out.octree = voxelize(out.mesh, kResolution);
  return out;
}

// Built once, on first use, for all benchmarks.
World& world() {
  static World w = make_world();
  return w;
}

void set_rays_counter(benchmark::State& state, double rays_per_iteration) {
  state.counters["Mrays"] = benchmark::Counter(
      rays_per_iteration * double(state.iterations()) * 1e-6, benchmark::Counter::kIsRate);
}

// Scene variants: range(0) = robust (0/1), range(1) = max_edge_m in dm (0: no split).
fpx::render::SceneConfig scene_config(const benchmark::State& state) {
  fpx::render::SceneConfig config;
  config.robust = state.range(0) != 0;
  config.max_edge_m = 0.1 * double(state.range(1));
  return config;
}

void BM_SceneBuild(benchmark::State& state) {
  World& w = world();
  const fpx::render::SceneConfig config = scene_config(state);
  std::size_t primitives = 0;
  for (auto _ : state) {
    Scene scene(w.mesh, config);
    primitives = scene.primitive_count();
  }
  state.counters["triangles"] = double(w.mesh.triangles.size());
  state.counters["primitives"] = double(primitives);
}

void BM_DepthCameraPackets16(benchmark::State& state) {
  World& w = world();
  const Scene scene(w.mesh, scene_config(state));
  std::size_t i = 0, valid = 0, images = 0;
  for (auto _ : state) {
    const auto image = w.camera.render(scene, w.poses[i++ % kPoses]);
    valid += image.valid_count();
    ++images;
  }
  set_rays_counter(state, 640.0 * 480.0);
  state.counters["valid_frac"] = double(valid) / (double(images) * 640.0 * 480.0);
  // Pixels over all 16 poses whose depth differs by more than 1 mm from the
  // reference scene (rays slipping through shared edges or vertices).
  std::size_t differ = 0;
  for (const SE3& pose : w.poses) {
    const auto a = w.camera.render(*w.reference, pose), b = w.camera.render(scene, pose);
    for (std::size_t k = 0; k < a.depth.size(); ++k)
      differ += std::abs(a.depth[k] - b.depth[k]) > 1e-3f ? 1 : 0;
  }
  state.counters["differ_px"] = double(differ);
}

void BM_Intersect(benchmark::State& state, CastMethod method, bool coherent) {
  World& w = world();
  const Scene scene(w.mesh, scene_config(state));
  std::vector<Hit> hits(w.rays[0].size());
  std::size_t i = 0;
  for (auto _ : state) {
    scene.intersect(w.rays[i++ % kPoses], hits, CastOptions{method, coherent});
    benchmark::DoNotOptimize(hits.data());
  }
  set_rays_counter(state, double(hits.size()));
}

void BM_OccludedBatch(benchmark::State& state) {
  World& w = world();
  std::vector<std::uint8_t> occluded(w.segments.size());
  for (auto _ : state) {
    w.scene->occluded(w.segments, occluded);
    benchmark::DoNotOptimize(occluded.data());
  }
  set_rays_counter(state, double(w.segments.size()));
}

// OctoMap castRay on every kOctoMapStride-th ray of each image (same origin,
// direction and range), through the occupied surface voxels; unknown cells
// count as free (ignoreUnknownCells), as free space is not mapped here.
void BM_OctoMapCastRay(benchmark::State& state) {
  World& w = world();
  std::size_t i = 0, cast = 0, same_outcome = 0, within_voxel = 0, embree_hits = 0;
  double abs_diff_sum = 0.0;
  std::vector<Hit> hits(w.rays[0].size());
  for (auto _ : state) {
    const std::size_t pose = i++ % kPoses;
    const std::vector<Ray>& rays = w.rays[pose];
    state.PauseTiming();
    w.scene->intersect(rays, hits);
    state.ResumeTiming();
    for (std::size_t k = 0; k < rays.size(); k += kOctoMapStride) {
      const Ray& r = rays[k];
      const octomap::point3d o(r.origin.x(), r.origin.y(), r.origin.z());
      const octomap::point3d d(r.direction.x(), r.direction.y(), r.direction.z());
      octomap::point3d end;
      const bool hit = w.octree->castRay(o, d, end, true, double(r.t_max));
      ++cast;
      // Agreement: the same hit/miss outcome; for hits, whether the hit voxel
      // centre lies within one voxel diagonal of Embree's exact hit point
      // (grazing rays meet the voxelized floor up to 0.1 / slope early).
      if (hits[k].valid()) ++embree_hits;
      if (hit == hits[k].valid()) {
        ++same_outcome;
        if (hit) {
          const Eigen::Vector3f p = r.origin + hits[k].distance * r.direction;
          const Eigen::Vector3f e(end.x(), end.y(), end.z());
          abs_diff_sum += std::abs((e - r.origin).norm() - hits[k].distance);
          if ((p - e).norm() < float(std::sqrt(3.0) * kResolution)) ++within_voxel;
        }
      }
    }
  }
  set_rays_counter(state, double((w.rays[0].size() + kOctoMapStride - 1) / kOctoMapStride));
  state.counters["same_outcome"] = double(same_outcome) / double(cast);
  state.counters["within_voxel"] =
      double(within_voxel) / double(std::max<std::size_t>(1, embree_hits));
  state.counters["mean_abs_diff_m"] = abs_diff_sum / double(std::max<std::size_t>(1, embree_hits));
  state.counters["hit_frac"] = double(embree_hits) / double(cast);
  state.counters["voxels"] = double(w.octree->size());
}

// {robust, max_edge_m [dm]}
#define FPX_SCENE_VARIANTS            \
  ArgNames({"robust", "max_edge_dm"}) \
      ->Args({1, 0})                  \
      ->Args({0, 0})                  \
      ->Args({1, 20})                 \
      ->Args({0, 20})                 \
      ->Args({1, 40})                 \
      ->Args({1, 80})
BENCHMARK(BM_SceneBuild)->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthCameraPackets16)->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Intersect, packet16, CastMethod::kPacket16, true)
    ->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Intersect, stream_coherent, CastMethod::kStream, true)
    ->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Intersect, stream_incoherent, CastMethod::kStream, false)
    ->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Intersect, single, CastMethod::kSingle, true)
    ->FPX_SCENE_VARIANTS->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OccludedBatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OctoMapCastRay)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

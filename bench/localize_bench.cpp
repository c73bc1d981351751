// One floor-plan localization update (target: <= 5 ms on one core):
// the mapping camera's depth image (96 x 72, 90 deg, 5 m) rendered at poses
// along the maze's visibility route, placed with an estimate 0.3 m / 3 deg
// off, matched against the plan's visible walls (CGAL visibility polygon +
// PCL GICP, coarse to fine). Results: bench/results/localize.md.

#include <benchmark/benchmark.h>

#include <numbers>

#include "fpx/coverage/route.hpp"
#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/floorplan/plan_localizer.hpp"

namespace {

using namespace fpx;

struct Frame {
  std::vector<Eigen::Vector3f> points;  // placed with the estimate
  floorplan::Pose2 body, camera;        // estimated
};

const std::vector<Frame>& frames() {
  static const std::vector<Frame> out = [] {
    const explorer::World world(floorplan::import_environment("maze"), {}, 0);
    coverage::RouteConfig rc;
    rc.sensor.fov_rad = std::numbers::pi / 2.0;
    const auto route =
        coverage::plan_visibility_route(world.plan(), world.start().position.head<2>(), rc);
    const render::DepthCamera camera(explorer::MappingConfig{}.camera);
    std::vector<Frame> frames;
    for (std::size_t k = 0; k + 1 < route.path.size() && frames.size() < 64; ++k) {
      const Eigen::Vector2d a = route.path[k], b = route.path[k + 1];
      const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
      geometry::SE3 T_W_B;
      T_W_B.translation = {a.x(), a.y(), 1.5};
      T_W_B.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
      geometry::SE3 D;  // estimate = D * truth
      D.translation = {0.3, -0.2, 0.0};
      D.rotation = Eigen::AngleAxisd(3.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ());
      const geometry::SE3 T_est = D * T_W_B;
      const geometry::SE3 T_W_C = T_W_B * camera.config().T_B_C;
      const geometry::SE3 T_W_C_est = T_est * camera.config().T_B_C;
      const render::DepthImage image = camera.render(world.scene(), T_W_C);
      Frame f;
      for (int v = 0; v < image.height; ++v)
        for (int u = 0; u < image.width; ++u)
          if (image.at(u, v) > 0.0f)
            f.points.push_back(
                (T_W_C_est * (double(image.at(u, v)) * camera.pixel_direction(u, v).cast<double>()))
                    .cast<float>());
      const double yaw_est = yaw + 3.0 * std::numbers::pi / 180.0;
      f.body = {T_est.translation.x(), T_est.translation.y(), yaw_est};
      f.camera = {T_W_C_est.translation.x(), T_W_C_est.translation.y(), yaw_est};
      frames.push_back(std::move(f));
    }
    return frames;
  }();
  return out;
}

void BM_LocalizeMaze(benchmark::State& state) {
  const auto& fs = frames();
  const floorplan::PlanLocalizer localizer(floorplan::import_environment("maze").plan);
  std::size_t k = 0, accepted = 0, updates = 0;
  for (auto _ : state) {
    const Frame& f = fs[k++ % fs.size()];
    const auto u = localizer.localize(f.points, f.body, f.camera);
    accepted += u.accepted();
    ++updates;
    benchmark::DoNotOptimize(u);
  }
  state.counters["accepted_fraction"] = double(accepted) / double(updates);
  state.counters["frames"] = double(fs.size());
}
BENCHMARK(BM_LocalizeMaze)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// Embree scene construction and the batched intersect / occlusion queries.

#include "fpx/render/scene.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string>

#include "scene_impl.hpp"

namespace fpx::render {
namespace {

// Rays are converted in chunks on the stack, so a batch of any size costs no
// heap allocation (256 RTCRayHit = 20 KiB).
constexpr std::size_t kChunk = 256;

void check(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("embree: ") + what + " failed (error " +
                             std::to_string(int(error)) + ")");
}

RTCBuildQuality to_embree(BuildQuality quality) {
  switch (quality) {
    case BuildQuality::kLow:
      return RTC_BUILD_QUALITY_LOW;
    case BuildQuality::kMedium:
      return RTC_BUILD_QUALITY_MEDIUM;
    case BuildQuality::kHigh:
      break;
  }
  return RTC_BUILD_QUALITY_HIGH;
}

void set_ray(RTCRay& r, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
             float t_near, float t_far) {
  r.org_x = origin.x();
  r.org_y = origin.y();
  r.org_z = origin.z();
  r.tnear = t_near;
  r.dir_x = direction.x();
  r.dir_y = direction.y();
  r.dir_z = direction.z();
  r.time = 0.0f;
  r.tfar = t_far;
  r.mask = std::numeric_limits<unsigned>::max();
  r.id = 0;
  r.flags = 0;
}

void set_rayhit(RTCRayHit& rh, const Ray& ray) {
  set_ray(rh.ray, ray.origin, ray.direction, 0.0f, ray.t_max);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

/// Segment -> ray with t in [eps, |to - from| - eps] along the unit direction.
/// Returns false for a segment too short to test.
bool segment_ray(const Segment& s, float eps, RTCRay& r) {
  const Eigen::Vector3f d = s.to - s.from;
  const float length = d.norm();
  if (!(length > 2.0f * eps)) return false;
  set_ray(r, s.from, d / length, eps, length - eps);
  return true;
}

/// Splits triangle (a, b, c) at the midpoint of its longest edge until no edge
/// exceeds `max_edge`; appends new vertices to `vertices` and the pieces to `out`.
void split_triangle(std::vector<Eigen::Vector3f>& vertices, std::array<unsigned, 3> t,
                    float max_edge, std::vector<std::array<unsigned, 3>>& out, int depth = 0) {
  float longest = 0.0f;
  int e = 0;  // edge e runs from t[e] to t[(e + 1) % 3]
  for (int k = 0; k < 3; ++k) {
    const float l = (vertices[t[std::size_t(k)]] - vertices[t[std::size_t((k + 1) % 3)]]).norm();
    if (l > longest) {
      longest = l;
      e = k;
    }
  }
  // Depth cap: 2^24 pieces at most per triangle, also for non-finite input.
  if (!(longest > max_edge) || depth >= 24) {
    out.push_back(t);
    return;
  }
  const unsigned a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)],
                 c = t[std::size_t((e + 2) % 3)];
  vertices.push_back(0.5f * (vertices[a] + vertices[b]));
  const auto m = unsigned(vertices.size() - 1);
  // Both halves keep the winding of (a, b, c).
  split_triangle(vertices, {a, m, c}, max_edge, out, depth + 1);
  split_triangle(vertices, {m, b, c}, max_edge, out, depth + 1);
}

}  // namespace

Scene::Scene(const geometry::TriangleMesh& mesh, const SceneConfig& config)
    : impl_(std::make_unique<Impl>()) {
  const std::size_t nt = mesh.triangles.size();
  const std::size_t nv = mesh.vertices.size();
  if (mesh.texture.size() != nt || mesh.surface.size() != nt)
    throw std::invalid_argument(
        "render::Scene: texture/surface arrays must have one entry per triangle");
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || std::size_t(t[k]) >= nv)
        throw std::invalid_argument("render::Scene: vertex index out of range");
  impl_->texture = mesh.texture;
  impl_->surface = mesh.surface;

  const std::string device_config =
      config.build_threads > 0 ? "threads=" + std::to_string(config.build_threads) : "";
  impl_->device = rtcNewDevice(device_config.empty() ? nullptr : device_config.c_str());
  if (!impl_->device) throw std::runtime_error("embree: rtcNewDevice failed");

  impl_->scene = rtcNewScene(impl_->device);
  check(impl_->device, "rtcNewScene");
  rtcSetSceneBuildQuality(impl_->scene, to_embree(config.quality));
  rtcSetSceneFlags(impl_->scene, config.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);

  // Split long triangles (in float, as Embree stores them) and remember where
  // every piece came from.
  std::vector<Eigen::Vector3f> points;
  points.reserve(nv);
  for (const Eigen::Vector3d& v : mesh.vertices) points.push_back(v.cast<float>());
  std::vector<std::array<unsigned, 3>> pieces;
  pieces.reserve(nt);
  impl_->original.reserve(nt);
  const float max_edge =
      config.max_edge_m > 0.0 ? float(config.max_edge_m) : std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < nt; ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    split_triangle(points, {unsigned(t[0]), unsigned(t[1]), unsigned(t[2])}, max_edge, pieces);
    impl_->original.resize(pieces.size(), std::uint32_t(i));
  }

  if (!pieces.empty()) {
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geometry, to_embree(config.quality));
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), points.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), pieces.size()));
    check(impl_->device, "rtcSetNewGeometryBuffer");
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int k = 0; k < 3; ++k) vertices[3 * i + std::size_t(k)] = points[i][k];
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (int k = 0; k < 3; ++k) indices[3 * i + std::size_t(k)] = pieces[i][std::size_t(k)];
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  check(impl_->device, "rtcCommitScene");
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

std::size_t Scene::triangle_count() const { return impl_->texture.size(); }

std::size_t Scene::primitive_count() const { return impl_->original.size(); }

Hit Scene::intersect(const Ray& ray) const {
  RTCIntersectContext context = make_context(true);
  RTCRayHit rh;
  set_rayhit(rh, ray);
  rtcIntersect1(impl_->scene, &context, &rh);
  return impl_->make_hit(rh.hit.geomID, rh.hit.primID, rh.ray.tfar);
}

void Scene::intersect(std::span<const Ray> rays, std::span<Hit> hits,
                      const CastOptions& options) const {
  if (rays.size() != hits.size())
    throw std::invalid_argument("render::Scene::intersect: rays and hits differ in size");
  RTCIntersectContext context = make_context(options.coherent);
  const std::size_t n = rays.size();

  if (options.method == CastMethod::kSingle) {
    for (std::size_t i = 0; i < n; ++i) {
      RTCRayHit rh;
      set_rayhit(rh, rays[i]);
      rtcIntersect1(impl_->scene, &context, &rh);
      hits[i] = impl_->make_hit(rh.hit.geomID, rh.hit.primID, rh.ray.tfar);
    }
    return;
  }

  if (options.method == CastMethod::kPacket16) {
    alignas(64) RTCRayHit16 packet;
    alignas(64) std::array<int, 16> valid;
    for (std::size_t base = 0; base < n; base += 16) {
      const std::size_t m = std::min<std::size_t>(16, n - base);
      for (std::size_t j = 0; j < 16; ++j) {
        const bool active = j < m;
        valid[j] = active ? -1 : 0;
        const Ray& r = rays[base + (active ? j : 0)];
        packet.ray.org_x[j] = r.origin.x();
        packet.ray.org_y[j] = r.origin.y();
        packet.ray.org_z[j] = r.origin.z();
        packet.ray.tnear[j] = 0.0f;
        packet.ray.dir_x[j] = r.direction.x();
        packet.ray.dir_y[j] = r.direction.y();
        packet.ray.dir_z[j] = r.direction.z();
        packet.ray.time[j] = 0.0f;
        packet.ray.tfar[j] = r.t_max;
        packet.ray.mask[j] = std::numeric_limits<unsigned>::max();
        packet.ray.id[j] = unsigned(j);
        packet.ray.flags[j] = 0;
        packet.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid.data(), impl_->scene, &context, &packet);
      for (std::size_t j = 0; j < m; ++j)
        hits[base + j] =
            impl_->make_hit(packet.hit.geomID[j], packet.hit.primID[j], packet.ray.tfar[j]);
    }
    return;
  }

  // kStream: rtcIntersect1M over stack chunks.
  std::array<RTCRayHit, kChunk> buffer;
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t m = std::min(kChunk, n - base);
    for (std::size_t j = 0; j < m; ++j) set_rayhit(buffer[j], rays[base + j]);
    rtcIntersect1M(impl_->scene, &context, buffer.data(), unsigned(m), sizeof(RTCRayHit));
    for (std::size_t j = 0; j < m; ++j)
      hits[base + j] =
          impl_->make_hit(buffer[j].hit.geomID, buffer[j].hit.primID, buffer[j].ray.tfar);
  }
}

bool Scene::occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                     const OcclusionConfig& config) const {
  RTCRay r;
  if (!segment_ray(Segment{from, to}, config.end_epsilon_m, r)) return false;
  RTCIntersectContext context = make_context(true);
  rtcOccluded1(impl_->scene, &context, &r);
  // Embree marks an occluded ray by setting tfar to -inf.
  return r.tfar < 0.0f;
}

void Scene::occluded(std::span<const Segment> segments, std::span<std::uint8_t> occluded,
                     const OcclusionConfig& config) const {
  if (segments.size() != occluded.size())
    throw std::invalid_argument("render::Scene::occluded: segments and results differ in size");
  RTCIntersectContext context = make_context(false);
  std::array<RTCRay, kChunk> buffer;
  std::array<std::size_t, kChunk> index;
  const std::size_t n = segments.size();
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t end = std::min(n, base + kChunk);
    std::size_t m = 0;
    for (std::size_t i = base; i < end; ++i) {
      occluded[i] = 0;
      if (segment_ray(segments[i], config.end_epsilon_m, buffer[m])) index[m++] = i;
    }
    if (m == 0) continue;
    rtcOccluded1M(impl_->scene, &context, buffer.data(), unsigned(m), sizeof(RTCRay));
    for (std::size_t j = 0; j < m; ++j) occluded[index[j]] = buffer[j].tfar < 0.0f ? 1 : 0;
  }
}

}  // namespace fpx::render

#pragma once
// An Embree 3 scene built once from a triangle mesh (one geometry, one BVH),
// with batched ray casting and occlusion queries. Embree stays behind a pimpl:
// this header does not include it.
//
// Thread safety: all queries are const and may run concurrently from several
// threads on one Scene (Embree's traversal is reentrant).

#include <cstdint>
#include <memory>
#include <span>

#include "fpx/geometry/triangle_mesh.hpp"
#include "fpx/render/ray.hpp"

namespace fpx::render {

enum class BuildQuality : std::uint8_t { kLow, kMedium, kHigh };

struct SceneConfig {
  /// BVH quality: kHigh (SAH with spatial splits) builds a little slower and
  /// traverses a little faster; the scene is built once, so high is the default.
  BuildQuality quality = BuildQuality::kHigh;
  /// Embree's RTC_SCENE_FLAG_ROBUST: watertight traversal (no ray slips
  /// through a shared edge or vertex). On the maze it costs ~30 % of the packet
  /// throughput (22.9 vs 31.7 Mrays/s) and changed no pixel of 16 test images (4.9 M rays,
  /// bench/results/render.md), so it is off by default; turn it on where a
  /// single leaking ray matters.
  bool robust = false;
  /// Triangles with an edge longer than this are split (longest edge first, at
  /// its midpoint, so the surface is unchanged and stays conforming) before
  /// the BVH build: the long slivers of a triangulated floor or ceiling have
  /// bounding boxes spanning the building. Hits still report the original
  /// triangle index. On the maze it gains only ~4 % (robust) and costs build
  /// time; without `robust` the extra edges and vertex fans let rays slip
  /// through (seen in the tests). 0: no split [m].
  double max_edge_m = 0.0;
  /// Worker threads Embree may use for the BVH build; 0: Embree's default (all).
  int build_threads = 0;
};

/// How a batch of rays is handed to Embree.
enum class CastMethod : std::uint8_t {
  kStream,    ///< rtcIntersect1M (Embree repacks the stream into packets)
  kPacket16,  ///< rtcIntersect16 on consecutive groups of 16 rays (order them coherently)
  kSingle,    ///< one rtcIntersect1 per ray (reference; slowest)
};

struct CastOptions {
  CastMethod method = CastMethod::kStream;  ///< see CastMethod
  /// Hint that neighbouring rays are coherent (camera tiles): Embree's
  /// RTC_INTERSECT_CONTEXT_FLAG_COHERENT; otherwise INCOHERENT (random rays).
  bool coherent = true;
};

struct OcclusionConfig {
  /// Both ends of a segment are pulled in by this much before testing, so a
  /// point lying on a surface (a landmark) does not occlude itself [m].
  float end_epsilon_m = 1e-3f;
};

class Scene {
 public:
  /// Builds the BVH. Throws std::runtime_error if Embree fails and
  /// std::invalid_argument for a mesh with out-of-range vertex indices or a
  /// texture/surface array of the wrong size.
  explicit Scene(const geometry::TriangleMesh& mesh, const SceneConfig& config = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  std::size_t triangle_count() const;   ///< of the input mesh
  std::size_t primitive_count() const;  ///< triangles in the BVH after splitting

  /// Nearest hit per ray in (0, t_max]; hits.size() must equal rays.size().
  void intersect(std::span<const Ray> rays, std::span<Hit> hits,
                 const CastOptions& options = {}) const;
  /// One ray (rtcIntersect1).
  Hit intersect(const Ray& ray) const;

  /// True if any surface lies strictly between `from` and `to` (ends pulled in
  /// by config.end_epsilon_m). A segment shorter than 2 epsilon is never occluded.
  bool occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                const OcclusionConfig& config = {}) const;
  /// Batched occlusion (rtcOccluded1M): occluded[i] = 1 if segment i is blocked,
  /// else 0; occluded.size() must equal segments.size().
  void occluded(std::span<const Segment> segments, std::span<std::uint8_t> occluded,
                const OcclusionConfig& config = {}) const;

  struct Impl;
  /// For the render module's own sources (camera packets); opaque elsewhere.
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpx::render

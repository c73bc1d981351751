#pragma once
// Private to render/src: the Embree handles behind Scene's pimpl, shared with
// the depth camera so it can cast packets directly.

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "fpx/render/ray.hpp"
#include "fpx/render/scene.hpp"

namespace fpx::render {

struct Scene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<geometry::TextureClass> texture;  ///< per triangle
  std::vector<std::uint8_t> surface;            ///< per triangle
  /// Embree primitive -> mesh triangle (primitives are split triangles).
  std::vector<std::uint32_t> original;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  /// Hit record for primitive `prim` at ray parameter `t` (or no hit).
  Hit make_hit(unsigned geom_id, unsigned prim, float t) const {
    Hit hit;
    if (geom_id == RTC_INVALID_GEOMETRY_ID) return hit;
    const std::uint32_t tri = original[prim];
    hit.distance = t;
    hit.triangle = tri;
    hit.texture = texture[tri];
    hit.surface = surface[tri];
    return hit;
  }
};

/// An intersect context with the coherence hint set.
inline RTCIntersectContext make_context(bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return context;
}

}  // namespace fpx::render

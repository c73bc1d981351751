#pragma once
// The depth images the agent's map was built from, each anchored to the
// keyframe it was taken after, so that the map can be built again once the
// pose graph has moved the keyframes (a loop closure, a floor-plan fix): the
// re-integration voxblox and maplab run after an optimization, here online.
//
// A scan taken at raw odometry pose T_O_C after keyframe K is kept with
//   T_K_C = T_O_K^-1 T_O_C,
// its camera pose relative to K along the (locally exact) odometry; once the
// graph has moved K to T_W_K, the scan's corrected camera pose is
//   T_W_C = T_W_K T_K_C.
// Agent knowledge only: its own images, its own keyframe estimates.

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <vector>

#include "fpx/explorer/sim/keyframes.hpp"
#include "fpx/geometry/se3.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

struct MapReintegrationConfig {
  /// Off: every scan stays where it was first placed, however the pose graph
  /// corrects the keyframes later.
  bool enabled = false;
  /// The map is built again when a kept scan's corrected camera position lies
  /// farther than this from where it was integrated (two voxels) [m].
  double min_shift_m = 0.3;
  /// ... but at most once per this much simulated time (the rebuild is the
  /// cost: every kept scan is inserted again) [s].
  double min_interval_s = 30.0;
  /// True: a correction beyond min_shift_m starts a rebuild by itself. False:
  /// only the agent's request does (FlightSimulator::request_map_rebuild, a
  /// planner's recovery when its map holds it in place).
  bool automatic = true;
  /// std::invalid_argument naming the first bad field.
  void validate() const;
};

/// One kept depth image: z in millimetres (0: no return, kDropoutMm: no value).
struct ArchivedScan {
  static constexpr std::uint16_t kDropoutMm = 0xFFFF;
  std::size_t index = 0;       ///< the scan's number in the run, from 0 [-]
  std::uint32_t keyframe = 0;  ///< the newest keyframe when it was taken [-]
  geometry::SE3 T_K_C;         ///< camera pose relative to that keyframe
  int width = 0;               ///< [px]
  int height = 0;              ///< [px]
  std::vector<std::uint16_t> depth_mm;
  /// The depth image again (to the millimetre).
  render::DepthImage image() const;
};

/// A scan with the camera pose it is (re)integrated at.
struct PlacedScan {
  std::shared_ptr<const ArchivedScan> scan;
  geometry::SE3 T_W_C;
};

/// The scans whose keyframes the pose graph may still move. A keyframe older
/// than the optimization window (PoseGraphConfig::max_window) never moves
/// again: its scans are handed out once, at their final poses, for a map of
/// the settled part that a rebuild starts from, and are then forgotten.
class ScanArchive {
 public:
  /// Keeps `image`, taken at raw odometry pose T_O_C after `keyframe` and
  /// integrated at T_W_C_used.
  void add(const Keyframe& keyframe, const geometry::SE3& T_O_C, const geometry::SE3& T_W_C_used,
           const render::DepthImage& image);
  /// The largest distance between a kept scan's corrected camera position
  /// T_W_K T_K_C (`keyframes` indexed by id) and the one it was integrated at [m].
  double max_shift(std::span<const Keyframe> keyframes) const;
  /// How many kept scans belong to keyframes before `first_movable` [-].
  std::size_t settled(std::uint32_t first_movable) const;
  /// settled(first_movable) >= n, without counting (per tick) [-].
  bool has_settled(std::size_t n, std::uint32_t first_movable) const;
  /// Removes those scans and returns them at their final poses, in order.
  std::vector<PlacedScan> take_settled(std::span<const Keyframe> keyframes,
                                       std::uint32_t first_movable);
  /// Every kept scan at its corrected pose, in order; from now on these are
  /// the poses they are integrated at.
  std::vector<PlacedScan> place(std::span<const Keyframe> keyframes);
  std::size_t size() const { return kept_.size(); }       ///< kept scans [-]
  std::size_t next_index() const { return next_index_; }  ///< scans added so far [-]
  std::size_t memory_bytes() const;                       ///< of the kept images [bytes]

 private:
  struct Kept {
    std::shared_ptr<const ArchivedScan> scan;
    Eigen::Vector3d integrated_at;  // camera position in the map now [m]
  };
  std::deque<Kept> kept_;
  std::size_t next_index_ = 0;
};

}  // namespace fpx::explorer

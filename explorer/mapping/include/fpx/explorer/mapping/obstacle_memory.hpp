#pragma once
// The agent's short-term obstacle memory: the surface points of its last
// depth images, kept in the raw odometry frame O. The occupancy map is built
// with the pose estimate of each moment, so after a long drift or a loop
// closure the map no longer agrees with itself; the points of the last few
// seconds do (drift over seconds is centimetres), and a loop closure only
// changes T_W_O, through which queries in the agent's world frame are mapped.
// Segments are checked against these points before they are flown, as a
// reactive safety layer on a real robot would. Agent knowledge only.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "fpx/geometry/se3.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

struct ObstacleMemoryConfig {
  double horizon_s = 90.0;  ///< points older than this are forgotten [s]
  double cell_m = 0.25;     ///< hash-grid cell edge [m]
  double spacing_m = 0.08;  ///< a new point within this of a kept one refreshes it instead [m]
  int stride = 1;           ///< every stride-th pixel in u and v [-]
};

class ObstacleMemory {
 public:
  /// Throws std::invalid_argument for non-positive sizes.
  explicit ObstacleMemory(const ObstacleMemoryConfig& config = {});

  /// Adds the valid pixels of one depth image taken at `time_s` from the
  /// camera pose T_O_C (raw odometry frame).
  void add_scan(double time_s, const geometry::SE3& T_O_C, const render::DepthImage& image,
                const render::DepthCamera& camera);
  /// The current correction T_W_O of the SLAM estimate (changes at loop closures).
  void set_correction(const geometry::SE3& T_W_O);

  /// True when no remembered point lies within `clearance_m` of the segment
  /// a -> b (agent world frame), points the segment leads away from (its
  /// closest approach is the start) excepted.
  bool clear(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double clearance_m) const;
  std::size_t points() const;  ///< points within the horizon [-]
  /// The remembered points within the horizon whose agent-world height lies
  /// in [z_min, z_max] [m], in the agent world frame, in no particular order.
  std::vector<Eigen::Vector3d> points_in_band(double z_min, double z_max) const;

 private:
  struct Point {
    Eigen::Vector3f p_O;
    float time_s;
  };
  std::int64_t key(const Eigen::Vector3f& p) const;
  void forget_old();

  ObstacleMemoryConfig config_;
  std::unordered_map<std::int64_t, std::vector<Point>> cells_;
  geometry::SE3 T_O_W_;  // inverse of the current correction
  double now_s_ = 0.0;
  double last_forget_s_ = 0.0;
};

/// Where the floor under a point is taken to lie (floor_height).
struct FloorQuery {
  double radius_m = 3.0;     ///< points within this horizontal distance of the point [m], > 0
  double min_depth_m = 0.4;  ///< ... and at least this far below it [m], >= 0
  double max_depth_m = 2.5;  ///< ... and at most this far [m], > min_depth_m
  /// The floor is this quantile of their heights: low, because walls, boxes
  /// and tables put points above it and nothing lies below it [-], in [0, 1].
  double quantile = 0.1;
  std::size_t min_points = 30;  ///< fewer points give no floor [-]
};

/// The height of the floor under `p_W` (agent world frame) as the memory's
/// points show it, in the frame the points are in now [m]; none when fewer
/// than query.min_points lie in the query's cylinder. Throws
/// std::invalid_argument for a query out of range.
std::optional<double> floor_height(const ObstacleMemory& memory, const Eigen::Vector3d& p_W,
                                   const FloorQuery& query = {});

}  // namespace fpx::explorer

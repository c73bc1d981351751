#pragma once
// Viewpoints that see every wall: wall samples along the plan boundary,
// candidate positions in the free space shrunk by the robot radius, which
// samples each candidate sees within the sensor's range and field of view
// (exact visibility), and a greedy weighted set cover.

#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "fpx/geometry/polygon.hpp"
#include "fpx/geometry/visibility.hpp"

namespace fpx::coverage {

/// A point on a wall, standing for `length_m` of it.
struct WallSample {
  geometry::Point2 position;  ///< on the wall, nudged 1 mm into free space [m]
  geometry::Point2 normal;    ///< unit normal pointing into free space
  double length_m = 0.0;      ///< wall length this sample represents [m]
};

/// Samples every boundary edge of `free_region` (outer and holes) at the centres
/// of ceil(L / spacing) equal pieces, so the weights sum to the boundary length.
std::vector<WallSample> wall_samples(const geometry::PolygonWithHoles& free_region,
                                     double spacing_m = 0.25);

struct SensorModel {
  double range_m = 5.0;                     ///< max range [m]
  double fov_rad = 2.0 * std::numbers::pi;  ///< horizontal field of view [rad]; >= 2 pi all around
  /// A sample counts as seen only when the angle between the view ray and the
  /// wall normal is below this [rad]; pi/2 = no limit.
  double max_incidence_rad = std::numbers::pi / 2.0;
};

/// A viewing pose: position and, for fov < 2 pi, the sensor heading.
struct ViewPose {
  geometry::Point2 position;  ///< [m]
  double heading_rad = 0.0;   ///< CCW from +x [rad]; ignored when fov >= 2 pi
};

/// Decides which wall samples a pose sees: within range, within fov/2 of the
/// heading, under the incidence limit, and the closed segment from the pose to
/// the sample lies in the closed free region (exact CGAL predicates). That is
/// the sample lying in the range/fov-limited visibility polygon.
class WallVisibility {
 public:
  /// `visibility` must be built on the region the samples came from and outlive this.
  WallVisibility(const geometry::VisibilityComputer& visibility, std::vector<WallSample> samples,
                 const SensorModel& sensor);

  const std::vector<WallSample>& samples() const { return samples_; }
  double total_length_m() const { return total_length_m_; }

  /// Indices of samples seen from `position` with all headings allowed (the
  /// range, incidence and line-of-sight tests only), ascending.
  std::vector<std::size_t> seen_all_around(const geometry::Point2& position) const;
  /// Indices of samples seen from `pose` (heading used when fov < 2 pi), ascending.
  std::vector<std::size_t> seen(const ViewPose& pose) const;
  /// True when the sample at `index` lies within the fov of a sensor at
  /// `position` facing `heading_rad` (angle test only).
  bool in_fov(std::size_t index, const geometry::Point2& position, double heading_rad) const;
  /// The range, incidence and line-of-sight tests for one sample.
  bool sees(const geometry::Point2& position, std::size_t index) const;

 private:
  const geometry::VisibilityComputer* visibility_;
  std::vector<WallSample> samples_;
  SensorModel sensor_;
  double total_length_m_ = 0.0;
  // Uniform bucket grid over the samples, cell = range (or 1 m when unlimited).
  geometry::Point2 grid_origin_{0.0, 0.0};
  double cell_m_ = 1.0;
  int grid_w_ = 0;
  int grid_h_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;
};

struct ViewpointConfig {
  SensorModel sensor;
  double wall_sample_spacing_m = 0.1;  ///< distance between wall samples [m]
  double robot_radius_m = 0.3;         ///< candidates keep this clearance from walls [m]
  double candidate_spacing_m = 0.5;    ///< lattice pitch of the grid candidates [m]
  /// Extra candidates off each reflex corner of the plan (where the view around
  /// the corner opens), along the corner bisector.
  bool reflex_candidates = true;
  /// Headings tried per candidate when fov < 2 pi: max(this, ceil(4 pi / fov))
  /// evenly spaced, so neighbouring headings overlap by at least half the fov [count].
  std::size_t min_headings = 4;
  /// Wall samples that no lattice or corner candidate sees (pockets, the
  /// inner faces of notches) get targeted candidates: points on rays from the
  /// sample within +-75 deg of its normal, at distances from just beyond the
  /// robot radius to the sensor range; the first one in the reachable space
  /// that sees the sample is added.
  bool sample_candidates = true;
};

struct ViewpointSelection {
  std::vector<ViewPose> viewpoints;   ///< chosen, in selection order
  std::vector<WallSample> samples;    ///< all wall samples
  std::vector<bool> coverable;        ///< sample seen by at least one candidate (or the start)
  double wall_length_m = 0.0;         ///< total boundary length [m]
  double coverable_fraction = 0.0;    ///< coverable wall length / wall length [-]
  std::size_t candidates = 0;         ///< candidate positions tried [count]
  std::size_t sample_candidates = 0;  ///< of which targeted at samples the others missed [count]
  std::size_t poses = 0;              ///< candidate poses (positions x headings) [count]
};

/// Candidate positions: a lattice (pitch candidate_spacing_m, aligned to the
/// region's bounding box) and reflex-corner points, kept when they lie in
/// `reachable` (the eroded free component the robot moves in).
std::vector<geometry::Point2> viewpoint_candidates(const geometry::PolygonWithHoles& free_region,
                                                   const geometry::PolygonWithHoles& reachable,
                                                   const ViewpointConfig& config);

/// Whether a point lies in the space the robot moves in (closed).
using InRegion = std::function<bool(const geometry::Point2&)>;

/// As above, with an (indexed) membership test for `reachable`, whose bounding
/// box is given [m]. The polygon form tests membership by a full polygon scan.
std::vector<geometry::Point2> viewpoint_candidates(const geometry::PolygonWithHoles& free_region,
                                                   const Eigen::AlignedBox2d& reachable_box,
                                                   const InRegion& in_reachable,
                                                   const ViewpointConfig& config);

/// Greedy weighted set cover: repeatedly takes the pose that sees the most
/// not-yet-covered wall length (lazy evaluation; ties to the lower index) until
/// every coverable sample is covered, then drops poses that became redundant
/// (latest first). With fov >= 2 pi the samples seen from `start` (where every
/// route begins) count as covered before the first pick. When `reachable` is
/// given and config.sample_candidates is set, samples no candidate sees get
/// targeted candidates in it first (see ViewpointConfig::sample_candidates).
ViewpointSelection select_viewpoints(const WallVisibility& walls,
                                     std::vector<geometry::Point2> candidates,
                                     const std::optional<geometry::Point2>& start,
                                     const ViewpointConfig& config,
                                     const geometry::PolygonWithHoles* reachable = nullptr);
/// As above, with a membership test for the reachable space (empty: none given).
ViewpointSelection select_viewpoints(const WallVisibility& walls,
                                     std::vector<geometry::Point2> candidates,
                                     const std::optional<geometry::Point2>& start,
                                     const ViewpointConfig& config, const InRegion& in_reachable);

/// Wall length fraction seen from any of `poses` [-] (heading of each used when fov < 2 pi).
double seen_wall_fraction(const WallVisibility& walls, const std::vector<ViewPose>& poses);

/// Poses every `step_m` along a polyline (vertices included), heading along
/// the direction of motion.
std::vector<ViewPose> poses_along_path(const std::vector<geometry::Point2>& path, double step_m);

}  // namespace fpx::coverage

#pragma once
// The simulation loop for a given path (`fpx simulate`): fixed ticks of dt;
// per tick the MAV moves, the odometry/SLAM model steps, collisions are
// checked against the true world; at the mapping rate a depth image rendered
// at the *true* camera pose is integrated into the agent's OctoMap at the
// *estimated* camera pose. Deterministic: simulated time only, seeded
// generators, single-threaded state updates.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/explorer/sim/kinematics.hpp"
#include "fpx/explorer/sim/odometry.hpp"
#include "fpx/explorer/sim/scan_archive.hpp"
#include "fpx/explorer/sim/world.hpp"
#include "fpx/geometry/trajectory.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

/// How the path's waypoints are flown. A given path is a replay (the
/// dataset-generation use: what does SLAM make of this flight?), so the
/// default is kTruth; kEstimate is what a robot flying a pre-planned path on
/// its own estimate would do, and with routes that keep only 0.3 m from walls
/// it collides once drift exceeds the margin (the maze visibility route did
/// after 31 s).
enum class FollowMode : std::uint8_t {
  /// Honest: the waypoints are in the agent's (estimated) frame; at each
  /// segment start the target is mapped through the current drift,
  /// p_true = T_W_B_true T_W_B_est^-1 p_est, as the seed's trajectory
  /// transformer did. Drift moves the true flight off the path.
  kEstimate,
  /// The true MAV flies the waypoints exactly (ground truth data collection).
  kTruth,
};

struct MappingConfig {
  /// The mapping camera: a downsampled depth image, because OctoMap insertion
  /// (not rendering) is the cost (bench/results/simulate.md). 96 x 72
  /// over 90 deg puts neighbouring rays 0.94 deg apart, 8 cm at the 5 m range:
  /// still denser than the 0.15 m voxels everywhere in range.
  render::DepthCameraConfig camera = [] {
    render::DepthCameraConfig c;
    c.width = 96;
    c.height = 72;
    return c;
  }();
  double rate_hz = 2.0;  ///< depth images integrated per simulated second [1/s]
  VoxelMapConfig voxels;
  /// Pixels with no return (nothing within the camera's range) clear the free
  /// space along their ray up to the voxel map's max range.
  bool clear_no_return = true;
  /// Insert the scans on a second thread, in order (nothing reads the map
  /// during the flight), so the map is the same bytes either way. explore()
  /// also keeps its evaluation's observed-area raster on a worker by it.
  bool background_insertion = true;
  ObstacleMemoryConfig obstacles;  ///< the short-term obstacle memory of the safety check
  /// Build the map again from the kept scans at their corrected poses after
  /// the pose graph moved them (scan_archive.hpp).
  MapReintegrationConfig reintegration;
};

struct SimulationConfig {
  double dt = 0.05;  ///< tick [s]; overrides kinematics.dt and odometry.dt
  KinematicsConfig kinematics;
  OdometryConfig odometry;
  MappingConfig mapping;
  FollowMode follow = FollowMode::kTruth;
  /// The MAV is a sphere of this radius for collision checks against the
  /// true world (13 probe diameters per tick) [m].
  double collision_radius_m = 0.2;
  double log_rate_hz = 10.0;        ///< gt/est trajectory samples per simulated second [1/s]
  double max_duration_s = 14400.0;  ///< stop after this much simulated time [s]
};

struct CollisionEvent {
  std::int64_t tick = 0;                               ///< first tick in contact [-]
  double time = 0.0;                                   ///< [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< true position [m]
  double duration_s = 0.0;                             ///< time in contact [s]
};

struct SimulationStats {
  std::int64_t ticks = 0;           ///< [-]
  double duration_s = 0.0;          ///< simulated time [s]
  double distance_m = 0.0;          ///< true path length flown [m]
  std::size_t waypoints = 0;        ///< waypoints given [-]
  std::size_t waypoints_flown = 0;  ///< waypoints reached [-]
  bool timed_out = false;           ///< max_duration_s reached first
  double mean_tracked = 0.0;        ///< landmarks observed per tick [-]
  std::size_t scans = 0;            ///< depth images integrated [-]
  std::size_t rays = 0;             ///< rays inserted into the voxel map [-]
  std::size_t collision_ticks = 0;  ///< ticks in contact [-]
  std::size_t map_rebuilds = 0;     ///< maps built again after corrections [-]
};

struct SimulationResult {
  geometry::Trajectory ground_truth;  ///< true body poses at the log rate (evaluation only)
  geometry::Trajectory estimate;      ///< online SLAM estimate at the same stamps
  /// Raw VIO pose T_O_B at the same stamps (continuous: no loop-closure jumps).
  geometry::Trajectory odometry;
  std::vector<std::uint16_t> tracked;  ///< landmarks observed, at the same stamps [-]
  std::vector<Keyframe> keyframes;     ///< with their final (optimized) estimates
  std::vector<OdometryEvent> odometry_events;
  std::vector<CollisionEvent> collisions;
  std::unique_ptr<VoxelMap> map;     ///< the agent's map
  bool diverged = false;             ///< the true divergence (evaluation)
  bool divergence_detected = false;  ///< what the agent learnt (DivergenceDetector)
  LoopClosureStats loop_closures;    ///< candidates, accepted, rejected, false ones
  std::size_t floorplan_fixes = 0;   ///< floor-plan fixes in the pose graph (aided SLAM) [-]
  SimulationStats stats;
};

/// The simulation core, one tick at a time: the MAV, the odometry/SLAM
/// model, the agent's map and the collision checks. Planners drive it through
/// command(); `simulate_flight` drives it from a list of waypoints.
class FlightSimulator {
 public:
  /// Starts at rest at `start` (true pose = estimate).
  FlightSimulator(const World& world, const SimulationConfig& config, std::uint64_t seed,
                  const Waypoint& start);
  ~FlightSimulator();
  FlightSimulator(const FlightSimulator&) = delete;
  FlightSimulator& operator=(const FlightSimulator&) = delete;

  /// True when the MAV rests and no command is queued.
  bool idle() const;
  /// Queues a waypoint; with FollowMode::kEstimate it is in the agent's frame
  /// and mapped through the current drift.
  void command(const Waypoint& target);
  /// Flies through `waypoints` without stopping at their corners (CornerPath;
  /// the camera on each leg turns towards its end's yaw within `flight_cone_rad`).
  /// Only when idle; the waypoints are mapped like command()'s.
  void command_path(const std::vector<Waypoint>& waypoints, const CornerPathConfig& corners,
                    double flight_cone_rad);
  /// The leg of the fly-through path in flight, if one is [-].
  std::optional<std::size_t> path_leg() const;
  /// The distance left on the straight part of the leg in flight [m].
  std::optional<double> leg_remaining_m() const;
  /// ... of the path's last leg only [m].
  std::optional<double> last_leg_remaining_m() const;

  /// Extends the path in flight through `waypoints` (mapped like command()'s)
  /// without stopping at its end; false when it cannot (WaypointFollower::extend).
  bool extend_path(const std::vector<Waypoint>& waypoints, const CornerPathConfig& corners,
                   double flight_cone_rad);
  /// Brakes a fly-through path to rest in a straight line at a_max.
  void brake();
  void tick();

  std::int64_t ticks() const;
  /// The first tick from now on (this one included) whose pose gives a depth
  /// image for the map: at that tick the map holds what the camera sees there [-].
  std::int64_t next_scan_tick() const;
  double time() const;             ///< simulated [s]
  geometry::SE3 estimate() const;  ///< agent knowledge: the online SLAM estimate
  const VoxelMap& map();           ///< agent knowledge (waits for queued scans)
  /// How often the map was built again (MapReintegrationConfig): a planner
  /// keeping state derived from the map refreshes it when this changes [-].
  std::size_t map_rebuilds() const;
  /// Agent side: asks for the map to be built again from its kept scans at
  /// their corrected poses (MapReintegrationConfig, enabled), at the next tick
  /// its min_interval_s allows. False when nothing is kept or no kept scan
  /// has moved by more than min_shift_m (the map is as right as a rebuild
  /// would make it).
  bool request_map_rebuild();
  /// Agent knowledge: the surface points of the last seconds of depth images.
  const ObstacleMemory& obstacles() const;
  /// The agent marks the box of half-size `half_m` around its start free (its
  /// own body space, which the camera cannot see).
  void clear_start(const Eigen::Vector3d& half_m);
  /// Ground truth: for the simulator, the evaluator and labelled oracle planners only.
  const geometry::SE3& true_pose() const;
  double distance_m() const;       ///< true path length so far [m]
  std::size_t collisions() const;  ///< contact episodes so far [-]
  const OdometrySimulator& odometry() const;
  /// Floor-plan-aided SLAM (OdometryConfig::floorplan_fix): an accepted
  /// floor-plan pose of the body now (x, y, yaw) enters the pose graph.
  bool add_floorplan_fix(const Waypoint& fix);
  const SimulationConfig& config() const;

  /// Called with every depth image and the true camera pose it was rendered
  /// from (evaluation side: observed-area bookkeeping).
  using ScanObserver =
      std::function<void(const geometry::SE3& T_W_C_true, const render::DepthImage& image,
                         const render::DepthCamera& camera)>;
  void set_scan_observer(ScanObserver observer);
  /// Agent side: called with every depth image and the *estimated* camera
  /// pose it is placed with (what a floor-plan localizer may use).
  using AgentScanObserver =
      std::function<void(double time_s, const geometry::SE3& T_W_C_est,
                         const render::DepthImage& image, const render::DepthCamera& camera)>;
  void set_agent_scan_observer(AgentScanObserver observer);

  /// Ends the run (waits for the map) and hands over the logs.
  SimulationResult finish();

 private:
  // A waypoint of the agent's frame where the follower must fly to.
  Waypoint to_true_frame(const Waypoint& target) const;
  std::vector<Waypoint> to_true_frame(const std::vector<Waypoint>& targets) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// (simulated seconds so far, waypoints reached, waypoints in all).
using SimulationProgress = std::function<void(double, std::size_t, std::size_t)>;

/// Flies `waypoints` (the first is the start pose) through `world`. All
/// randomness comes from `seed` (odometry subsystems, depth noise).
SimulationResult simulate_flight(const World& world, const std::vector<Waypoint>& waypoints,
                                 const SimulationConfig& config, std::uint64_t seed,
                                 const SimulationProgress& progress = {});

}  // namespace fpx::explorer

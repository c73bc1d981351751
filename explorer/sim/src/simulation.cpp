#include "fpx/explorer/sim/simulation.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <stdexcept>

#include "fpx/explorer/sim/ordered_worker.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/explorer/sim/scene_line_of_sight.hpp"
#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

namespace {

geometry::SE3 body_pose(const Waypoint& w) {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(w.yaw, Eigen::Vector3d::UnitZ())), w.position};
}

// Every `period_s` of simulated time as a whole number of ticks (>= 1).
std::int64_t every_ticks(double rate_hz, double dt) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("rates must be > 0");
  return std::max<std::int64_t>(1, std::llround(1.0 / (rate_hz * dt)));
}

// 13 axes of the 3x3x3 neighbourhood (one of each +-pair), unit length. The
// collision probes are diameters along them, so a surface through the centre
// is hit too.
std::array<Eigen::Vector3f, 13> probe_axes() {
  std::array<Eigen::Vector3f, 13> out;
  std::size_t k = 0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const bool first_of_pair = x > 0 || (x == 0 && (y > 0 || (y == 0 && z > 0)));
        if (first_of_pair) out[k++] = Eigen::Vector3f(float(x), float(y), float(z)).normalized();
      }
  return out;
}

// Depth image -> world points placed with the estimated camera pose; pixels
// without a return become points just past the map's max range along their
// ray (OctoMap then only clears free space up to max range).
std::size_t image_points(const render::DepthCamera& camera, const render::DepthImage& image,
                         const geometry::SE3& T_W_C_est, const MappingConfig& config,
                         std::vector<Eigen::Vector3f>& out) {
  out.clear();
  const Eigen::Matrix3f R = T_W_C_est.rotation_matrix().cast<float>();
  const Eigen::Vector3f t = T_W_C_est.translation.cast<float>();
  const float beyond = static_cast<float>(config.voxels.max_range_m * 1.05);
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const float z = image.at(u, v);
      const Eigen::Vector3f d = camera.pixel_direction(u, v);
      Eigen::Vector3f p_C;
      if (z > 0.0f) {
        p_C = z * d;
      } else if (z == 0.0f && config.clear_no_return) {  // not a dropout
        p_C = beyond * d.normalized();
      } else {
        continue;
      }
      out.push_back(R * p_C + t);
    }
  return out.size();
}

}  // namespace

struct FlightSimulator::Impl {
  Impl(const World& world_in, const SimulationConfig& config_in, std::uint64_t seed,
       const Waypoint& start)
      : world(world_in),
        config(normalized(config_in)),
        map_every(every_ticks(config.mapping.rate_hz, config.dt)),
        log_every(every_ticks(config.log_rate_hz, config.dt)),
        seeds(seed),
        line_of_sight(world.scene()),
        T_W_B_start(body_pose(start)),
        follower(config.kinematics, start),
        odometry(config.odometry, world.landmarks(), line_of_sight,
                 OdometryRngs::from_seed(geometry::splitmix64(seeds)), T_W_B_start),
        depth_noise(geometry::splitmix64(seeds)),
        camera(config.mapping.camera),
        T_B_C(config.mapping.camera.T_B_C),
        noisy(config.mapping.camera.noise_stddev_m > 0.0 ||
              config.mapping.camera.noise_stddev_per_m2 > 0.0),
        axes(probe_axes()),
        radius(static_cast<float>(config.collision_radius_m)),
        obstacles(config.mapping.obstacles) {
    // The dense query mirror covers the world's footprint and height (with a
    // voxel margin); the octree answers anything outside.
    VoxelMapConfig voxels = config.mapping.voxels;
    if (!voxels.dense_bounds) {
      const Eigen::AlignedBox2d box = geometry::bounding_box(world.plan().free);
      const double margin = 1.0;
      voxels.dense_bounds = Eigen::AlignedBox3d(
          Eigen::Vector3d(box.min().x() - margin, box.min().y() - margin, -margin),
          Eigen::Vector3d(box.max().x() + margin, box.max().y() + margin,
                          world.environment().world.wall_height_m + margin));
    }
    result.map = std::make_unique<VoxelMap>(voxels);
    if (config.mapping.reintegration.enabled) settled_map = std::make_unique<VoxelMap>(voxels);
    inserter = std::make_unique<OrderedWorker>(config.mapping.background_insertion);
    last_position = T_W_B_start.translation;
    integrate(T_W_B_start, odometry.estimate());
    log_poses(0, T_W_B_start, odometry.estimate());
  }

  static SimulationConfig normalized(SimulationConfig c) {
    if (!(c.dt > 0.0)) throw std::invalid_argument("simulation: dt must be > 0");
    c.kinematics.dt = c.dt;
    c.odometry.dt = c.dt;
    c.mapping.reintegration.validate();
    return c;
  }

  void integrate(const geometry::SE3& T_W_B_true, const geometry::SE3& T_W_B_est) {
    const geometry::SE3 T_W_C_true = T_W_B_true * T_B_C;
    const render::Scene& scene = world.scene();
    const render::DepthImage image =
        noisy ? camera.render(scene, T_W_C_true, depth_noise) : camera.render(scene, T_W_C_true);
    if (observer) observer(T_W_C_true, image, camera);
    const geometry::SE3 T_W_C_est = T_W_B_est * T_B_C;
    if (agent_observer)
      agent_observer(static_cast<double>(follower.state().tick) * config.dt, T_W_C_est, image,
                     camera);
    obstacles.add_scan(static_cast<double>(follower.state().tick) * config.dt,
                       odometry.odometry_pose() * T_B_C, image, camera);
    if (config.mapping.reintegration.enabled)
      archive.add(odometry.keyframes().back(), odometry.odometry_pose() * T_B_C, T_W_C_est, image);
    result.stats.rays += image_points(camera, image, T_W_C_est, config.mapping, points);
    // Scans go into the map in submission order (on the worker when enabled).
    inserter->submit([map = result.map.get(), origin = T_W_C_est.translation,
                      points = std::move(points)] { map->insert(origin, points); });
    points = {};
    ++result.stats.scans;
  }

  void log_poses(std::int64_t tick, const geometry::SE3& T_true, const geometry::SE3& T_est) {
    const double t = static_cast<double>(tick) * config.dt;
    result.ground_truth.push_back(t, T_true);
    result.estimate.push_back(t, T_est);
    result.odometry.push_back(t, odometry.odometry_pose());
    result.tracked.push_back(static_cast<std::uint16_t>(std::min<std::size_t>(tracked_now, 65535)));
  }

  // The raw odometry drift D_O = T_W_B_true T_O_B^-1: what moves a path
  // flown on the estimate, loop closures aside (they move the estimate and
  // the agent's path alike).
  geometry::SE3 odometry_drift() const {
    return follower.state().T_W_B * odometry.odometry_pose().inverse();
  }

  void tick() {
    // A fly-through path is flown on the estimate: it drifts with it.
    if (!follower.flying_path()) {
      path_drift.reset();
    } else if (config.follow == FollowMode::kEstimate) {
      // The path moves with the drift, but no faster than the MAV flies: a
      // diverged VIO jumps by metres per tick, and a controller chasing it
      // moves at v_max at most; the rest follows on the next ticks.
      geometry::SE3 carried = odometry_drift();  // the drift the path carries from now on
      if (path_drift) {
        const geometry::SE3 change = carried * path_drift->inverse();
        const std::optional<geometry::SE3> part = limit_motion_at(
            change, follower.state().T_W_B.translation, config.kinematics.v_max * config.dt);
        follower.move_path(part ? *part : change);
        if (part) carried = *part * *path_drift;
      }
      path_drift = carried;
    }
    const MavState& state = follower.step();
    const OdometryStep step = odometry.step(state.tick, state.T_W_B);
    tracked_sum += static_cast<double>(step.n_tracked);
    tracked_now = step.n_tracked;
    result.stats.distance_m += (state.T_W_B.translation - last_position).norm();
    last_position = state.T_W_B.translation;

    const Eigen::Vector3f c = state.T_W_B.translation.cast<float>();
    for (std::size_t k = 0; k < axes.size(); ++k)
      probes[k] = {c - radius * axes[k], c + radius * axes[k]};
    world.scene().occluded(probes, hit, {0.0f});
    const bool contact = std::any_of(hit.begin(), hit.end(), [](std::uint8_t h) { return h; });
    if (contact) {
      ++result.stats.collision_ticks;
      if (!in_contact)
        result.collisions.push_back({state.tick, static_cast<double>(state.tick) * config.dt,
                                     state.T_W_B.translation, 0.0});
      result.collisions.back().duration_s += config.dt;
    }
    in_contact = contact;

    if (step.loop_closed) obstacles.set_correction(odometry.correction());
    if (state.tick % map_every == 0) integrate(state.T_W_B, step.T_W_B_est);
    if (state.tick % log_every == 0) log_poses(state.tick, state.T_W_B, step.T_W_B_est);
    if (config.mapping.reintegration.enabled) {
      if (step.loop_closed) note_correction();
      reintegrate_if_due();
    }
  }

  // MappingConfig::reintegration. The pose graph moved keyframes: is the map
  // now off by more than allowed?
  void note_correction() {
    if (config.mapping.reintegration.automatic && kept_scans_moved()) rebuild_pending = true;
  }

  // The agent asks: rebuilt at the next tick the interval allows, if the pose
  // graph has moved a kept scan by more than min_shift_m.
  bool request_rebuild() {
    if (!kept_scans_moved()) return false;
    rebuild_pending = true;
    return true;
  }

  // Scans are kept and the pose graph has moved one by more than min_shift_m.
  bool kept_scans_moved() const {
    const MapReintegrationConfig& c = config.mapping.reintegration;
    return c.enabled && archive.max_shift(odometry.keyframes()) > c.min_shift_m;
  }

  void reintegrate_if_due() {
    static constexpr std::size_t kSettleBatch = 600;  // scans (5 min at 2 Hz) [-]
    const double now = static_cast<double>(follower.state().tick) * config.dt;
    const bool due =
        rebuild_pending &&
        (!last_rebuild_s || now - *last_rebuild_s >= config.mapping.reintegration.min_interval_s);
    if (!due && !archive.has_settled(kSettleBatch, odometry.first_movable_keyframe())) return;
    if (due) {
      rebuild_pending = false;
      last_rebuild_s = now;
      ++result.stats.map_rebuilds;
    }
    submit_reintegration(due);
  }

  // Settled scans go into the settled map; a rebuild copies it and adds the
  // kept ones at their corrected poses. Queued behind the scans before it, so
  // later scans go into the rebuilt map.
  void submit_reintegration(bool rebuild) {
    const std::vector<Keyframe>& keyframes = odometry.keyframes();
    std::vector<PlacedScan> settled =
        archive.take_settled(keyframes, odometry.first_movable_keyframe());
    std::vector<PlacedScan> kept;
    if (rebuild) kept = archive.place(keyframes);
    inserter->submit([this, settled = std::move(settled), kept = std::move(kept), rebuild,
                      box = start_box, next = archive.next_index()] {
      integrate_placed(*settled_map, settled, box);
      if (!rebuild) return;
      VoxelMap rebuilt = settled_map->copy();
      integrate_placed(rebuilt, kept, box);
      if (box && box->after_scans >= next) rebuilt.mark_free(box->lo, box->hi);
      *result.map = std::move(rebuilt);
    });
  }

  struct StartBox {
    Eigen::Vector3d lo, hi;
    std::size_t after_scans = 0;  // marked free before the scan of this index
  };

  // Worker side: inserts `scans` in order, the start box before its scan.
  void integrate_placed(VoxelMap& map, const std::vector<PlacedScan>& scans,
                        const std::optional<StartBox>& box) const {
    std::vector<Eigen::Vector3f> pts;
    for (const PlacedScan& p : scans) {
      if (box && p.scan->index == box->after_scans) map.mark_free(box->lo, box->hi);
      image_points(camera, p.scan->image(), p.T_W_C, config.mapping, pts);
      map.insert(p.T_W_C.translation, pts);
    }
  }

  const World& world;
  const SimulationConfig config;
  const std::int64_t map_every, log_every;
  std::uint64_t seeds;
  const SceneLineOfSight line_of_sight;
  const geometry::SE3 T_W_B_start;
  WaypointFollower follower;
  OdometrySimulator odometry;
  std::mt19937_64 depth_noise;
  const render::DepthCamera camera;
  const geometry::SE3 T_B_C;
  const bool noisy;
  const std::array<Eigen::Vector3f, 13> axes;
  const float radius;
  std::array<render::Segment, 13> probes;
  std::array<std::uint8_t, 13> hit{};
  bool in_contact = false;
  SimulationResult result;
  std::unique_ptr<OrderedWorker> inserter;
  ObstacleMemory obstacles;
  std::vector<Eigen::Vector3f> points;
  std::size_t tracked_now = 0;
  double tracked_sum = 0.0;
  std::optional<geometry::SE3> path_drift;  // D_O when the path in flight last moved
  ScanArchive archive;                      // MappingConfig::reintegration
  std::unique_ptr<VoxelMap> settled_map;    // ... of the settled scans (worker side)
  std::optional<StartBox> start_box;        // clear_start()'s, again in every rebuild
  bool rebuild_pending = false;
  std::optional<double> last_rebuild_s;
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero();
  FlightSimulator::ScanObserver observer;
  FlightSimulator::AgentScanObserver agent_observer;
};

FlightSimulator::FlightSimulator(const World& world, const SimulationConfig& config,
                                 std::uint64_t seed, const Waypoint& start)
    : impl_(std::make_unique<Impl>(world, config, seed, start)) {}

FlightSimulator::~FlightSimulator() {
  if (impl_ && impl_->inserter) impl_->inserter->finish();
}

bool FlightSimulator::idle() const { return impl_->follower.idle(); }

Waypoint FlightSimulator::to_true_frame(const Waypoint& target) const {
  if (impl_->config.follow != FollowMode::kEstimate) return target;
  // Drift D = T_W_B_true T_W_B_est^-1 (yaw and translation only).
  const geometry::SE3 D = impl_->follower.state().T_W_B * impl_->odometry.estimate().inverse();
  return {D * target.position, target.yaw + yaw_of(D.rotation_matrix())};
}

std::vector<Waypoint> FlightSimulator::to_true_frame(const std::vector<Waypoint>& targets) const {
  std::vector<Waypoint> out;
  out.reserve(targets.size());
  for (const Waypoint& w : targets) out.push_back(to_true_frame(w));
  return out;
}

void FlightSimulator::command(const Waypoint& target) {
  impl_->follower.push(to_true_frame(target));
}

void FlightSimulator::command_path(const std::vector<Waypoint>& waypoints,
                                   const CornerPathConfig& corners, double flight_cone_rad) {
  impl_->follower.fly_through(to_true_frame(waypoints), corners, flight_cone_rad);
}

std::optional<std::size_t> FlightSimulator::path_leg() const { return impl_->follower.path_leg(); }
void FlightSimulator::brake() { impl_->follower.brake(); }
std::optional<double> FlightSimulator::leg_remaining_m() const {
  return impl_->follower.leg_remaining_m();
}
std::optional<double> FlightSimulator::last_leg_remaining_m() const {
  return impl_->follower.last_leg_remaining_m();
}
bool FlightSimulator::extend_path(const std::vector<Waypoint>& waypoints,
                                  const CornerPathConfig& corners, double flight_cone_rad) {
  return impl_->follower.extend(to_true_frame(waypoints), corners, flight_cone_rad);
}
void FlightSimulator::tick() { impl_->tick(); }
const ObstacleMemory& FlightSimulator::obstacles() const { return impl_->obstacles; }
void FlightSimulator::set_agent_scan_observer(AgentScanObserver observer) {
  impl_->agent_observer = std::move(observer);
}
void FlightSimulator::set_scan_observer(ScanObserver observer) {
  impl_->observer = std::move(observer);
}

std::int64_t FlightSimulator::ticks() const { return impl_->follower.state().tick; }
std::int64_t FlightSimulator::next_scan_tick() const {
  const std::int64_t every = impl_->map_every;
  return (ticks() + every - 1) / every * every;
}
double FlightSimulator::time() const { return static_cast<double>(ticks()) * impl_->config.dt; }
geometry::SE3 FlightSimulator::estimate() const { return impl_->odometry.estimate(); }
const geometry::SE3& FlightSimulator::true_pose() const { return impl_->follower.state().T_W_B; }
double FlightSimulator::distance_m() const { return impl_->result.stats.distance_m; }
std::size_t FlightSimulator::collisions() const { return impl_->result.collisions.size(); }
const OdometrySimulator& FlightSimulator::odometry() const { return impl_->odometry; }
bool FlightSimulator::add_floorplan_fix(const Waypoint& fix) {
  if (!impl_->odometry.add_floorplan_fix({fix.position, fix.yaw})) return false;
  impl_->note_correction();
  return true;
}
std::size_t FlightSimulator::map_rebuilds() const { return impl_->result.stats.map_rebuilds; }

bool FlightSimulator::request_map_rebuild() { return impl_->request_rebuild(); }
const SimulationConfig& FlightSimulator::config() const { return impl_->config; }

const VoxelMap& FlightSimulator::map() {
  impl_->inserter->drain();
  return *impl_->result.map;
}

void FlightSimulator::clear_start(const Eigen::Vector3d& half_m) {
  impl_->inserter->drain();
  const Eigen::Vector3d c = impl_->T_W_B_start.translation;
  impl_->result.map->mark_free(c - half_m, c + half_m);
  impl_->start_box = Impl::StartBox{c - half_m, c + half_m, impl_->archive.next_index()};
}

SimulationResult FlightSimulator::finish() {
  Impl& m = *impl_;
  m.inserter->finish();
  const MavState& last = m.follower.state();
  if (last.tick % m.log_every != 0) m.log_poses(last.tick, last.T_W_B, m.odometry.estimate());
  SimulationResult result = std::move(m.result);
  result.stats.ticks = last.tick;
  result.stats.duration_s = static_cast<double>(last.tick) * m.config.dt;
  result.stats.mean_tracked = last.tick > 0 ? m.tracked_sum / static_cast<double>(last.tick) : 0.0;
  result.keyframes = m.odometry.keyframes();
  result.odometry_events = m.odometry.events();
  result.diverged = m.odometry.diverged();
  result.divergence_detected = m.odometry.divergence_detected();
  result.loop_closures = m.odometry.loop_closure_stats();
  result.floorplan_fixes = m.odometry.floorplan_fixes();
  return result;
}

SimulationResult simulate_flight(const World& world, const std::vector<Waypoint>& waypoints,
                                 const SimulationConfig& config, std::uint64_t seed,
                                 const SimulationProgress& progress) {
  if (waypoints.empty()) throw std::invalid_argument("simulate_flight: no waypoint");
  FlightSimulator sim(world, config, seed, waypoints.front());
  const std::int64_t max_ticks = std::llround(sim.config().max_duration_s / sim.config().dt);
  std::size_t next = 1, flown = 1;
  bool timed_out = false;
  while (true) {
    if (sim.idle()) {
      flown = next;  // the start and every segment finished so far
      if (next >= waypoints.size()) break;
      sim.command(waypoints[next++]);
    }
    if (sim.ticks() >= max_ticks) {
      timed_out = true;
      break;
    }
    sim.tick();
    if (progress && sim.ticks() % 200 == 0) progress(sim.time(), next - 1, waypoints.size());
  }
  SimulationResult result = sim.finish();
  result.stats.waypoints = waypoints.size();
  result.stats.waypoints_flown = flown;
  result.stats.timed_out = timed_out;
  if (progress) progress(result.stats.duration_s, flown, waypoints.size());
  return result;
}

}  // namespace fpx::explorer

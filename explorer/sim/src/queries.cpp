#include "fpx/explorer/sim/queries.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/geometry/polygon.hpp"
#include "fpx/geometry/portable_random.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::explorer {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * geometry::uniform01(rng);
}

// The straight path keeps `clearance` from every wall segment (the plan's
// boundary, obstacles included) and starts inside the free region.
bool path_is_clear(const floorplan::Plan& plan, const std::vector<geometry::Segment2>& walls,
                   const geometry::Point2& a, const geometry::Point2& b, double clearance) {
  if (!geometry::contains(plan.free, a) || !geometry::contains(plan.free, b)) return false;
  const geometry::Segment2 path{a, b};
  for (const geometry::Segment2& w : walls) {
    // Segment-segment distance: the least of the four endpoint distances, or
    // zero when they cross (then an endpoint test alone would miss it).
    const double d = std::min(
        {geometry::point_segment_distance(a, w), geometry::point_segment_distance(b, w),
         geometry::point_segment_distance(w.a, path), geometry::point_segment_distance(w.b, path)});
    if (d < clearance) return false;
    const auto cross = [](const geometry::Point2& o, const geometry::Point2& p,
                          const geometry::Point2& q) {
      const Eigen::Vector2d u = p - o, v = q - o;
      return u.x() * v.y() - u.y() * v.x();
    };
    if (cross(a, b, w.a) * cross(a, b, w.b) < 0.0 && cross(w.a, w.b, a) * cross(w.a, w.b, b) < 0.0)
      return false;
  }
  return true;
}

}  // namespace

std::vector<QueryTrajectory> generate_queries(const World& world, const QueryConfig& config,
                                              std::uint64_t seed, const QueryProgress& progress) {
  const floorplan::Plan& plan = world.plan();
  const auto walls = geometry::boundary_segments(plan.free);
  const Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  const Eigen::AlignedBox3d& bounds = world.flight_bounds();
  const double z_lo = std::max(config.min_height_m, bounds.min().z());
  const double z_hi = std::min(config.max_height_m, bounds.max().z());
  if (!(z_hi >= z_lo)) throw std::runtime_error("queries: no flight height in the bounds");

  SimulationConfig sim = config.simulation;
  sim.follow = FollowMode::kTruth;  // the query is a recorded flight: the truth flies the path
  sim.kinematics.v_max = config.length_m / config.duration_s;
  sim.odometry.keyframes.min_translation = config.keyframe_spacing_m;
  sim.odometry.keyframes.min_rotation = config.keyframe_rotation_rad;
  sim.odometry.enable_loop_closure = false;  // 7 s: nothing to close
  sim.mapping.rate_hz = 1.0;                 // the query's own map is not used
  sim.max_duration_s = 4.0 * config.duration_s;

  std::vector<QueryTrajectory> queries;
  queries.reserve(config.count);
  std::uint64_t seed_state = seed;
  for (std::size_t i = 0; i < config.count; ++i) {
    std::mt19937_64 rng(geometry::splitmix64(seed_state));
    bool done = false;
    for (std::size_t attempt = 0; attempt < config.max_attempts && !done; ++attempt) {
      const geometry::Point2 a(uniform(rng, box.min().x(), box.max().x()),
                               uniform(rng, box.min().y(), box.max().y()));
      const double direction = uniform(rng, -std::numbers::pi, std::numbers::pi);
      const geometry::Point2 b =
          a + config.length_m * Eigen::Vector2d(std::cos(direction), std::sin(direction));
      const double za = uniform(rng, z_lo, z_hi);
      const double zb =
          std::clamp(za + uniform(rng, -config.max_climb_m, config.max_climb_m), z_lo, z_hi);
      const double yaw_a =
          direction + uniform(rng, -config.max_heading_offset_rad, config.max_heading_offset_rad);
      const double yaw_b = yaw_a + uniform(rng, -config.max_turn_rad, config.max_turn_rad);
      const std::uint64_t flight_seed = rng();
      if (!path_is_clear(plan, walls, a, b, config.clearance_m)) continue;
      const std::vector<Waypoint> path{{Eigen::Vector3d(a.x(), a.y(), za), yaw_a},
                                       {Eigen::Vector3d(b.x(), b.y(), zb), yaw_b}};
      SimulationResult flight = simulate_flight(world, path, sim, flight_seed);
      // Low clutter the 2D plan does not show, or a diverged estimate: draw again.
      if (!flight.collisions.empty() || flight.diverged || flight.keyframes.size() < 2) continue;
      QueryTrajectory q;
      q.id = static_cast<std::uint32_t>(i);
      // Frame Q: gravity-aligned at the first keyframe (its position and yaw;
      // roll and pitch are observable, so a 4-DoF alignment suffices).
      const geometry::SE3& T_O_B0 = flight.keyframes.front().T_O_B;
      const Eigen::Vector3d x0 = T_O_B0.rotation_matrix().col(0);
      const geometry::SE3 T_Q_O =
          geometry::SE3(Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(x0.y(), x0.x()),
                                                             Eigen::Vector3d::UnitZ())),
                        T_O_B0.translation)
              .inverse();
      for (Keyframe& kf : flight.keyframes) {
        kf.T_O_B = T_Q_O * kf.T_O_B;
        kf.T_W_B = kf.T_O_B;
      }
      q.keyframes = std::move(flight.keyframes);
      queries.push_back(std::move(q));
      done = true;
    }
    if (!done) throw std::runtime_error("queries: no collision-free query found");
    if (progress) progress(i + 1, config.count);
  }
  return queries;
}

}  // namespace fpx::explorer

#include "fpx/coverage/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::coverage {

namespace {

using geometry::Point2;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kNudge_m = 1e-3;  // samples sit this far inside free space

Point2 left_normal(const Point2& d) { return {-d.y(), d.x()}; }

bool all_around(const SensorModel& s) { return s.fov_rad >= kTwoPi; }

/// Wraps an angle to (-pi, pi].
double wrap(double a) {
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

std::vector<double> candidate_headings(const ViewpointConfig& config) {
  if (all_around(config.sensor)) return {0.0};
  const auto k = std::max<std::size_t>(
      config.min_headings,
      static_cast<std::size_t>(std::ceil(2.0 * kTwoPi / config.sensor.fov_rad)));
  std::vector<double> h(k);
  for (std::size_t i = 0; i < k; ++i)
    h[i] = kTwoPi * static_cast<double>(i) / static_cast<double>(k);
  return h;
}

}  // namespace

std::vector<WallSample> wall_samples(const geometry::PolygonWithHoles& free_region,
                                     double spacing_m) {
  if (!(spacing_m > 0.0)) throw std::invalid_argument("wall sample spacing must be positive");
  std::vector<WallSample> out;
  // Outer ring CCW and holes CW: free space is on the left of every directed edge.
  for (const auto& s : geometry::boundary_segments(free_region)) {
    const Point2 d = s.b - s.a;
    const double length = d.norm();
    if (length <= 0.0) continue;
    const Point2 normal = left_normal(d / length);
    const auto k = static_cast<std::size_t>(std::max(1.0, std::ceil(length / spacing_m)));
    const double nudge = std::min(kNudge_m, 0.25 * length / static_cast<double>(k));
    for (std::size_t i = 0; i < k; ++i) {
      const double t = (static_cast<double>(i) + 0.5) / static_cast<double>(k);
      out.push_back({s.a + t * d + nudge * normal, normal, length / static_cast<double>(k)});
    }
  }
  return out;
}

WallVisibility::WallVisibility(const geometry::VisibilityComputer& visibility,
                               std::vector<WallSample> samples, const SensorModel& sensor)
    : visibility_(&visibility), samples_(std::move(samples)), sensor_(sensor) {
  if (!(sensor.range_m > 0.0)) throw std::invalid_argument("sensor range must be positive");
  if (!(sensor.fov_rad > 0.0)) throw std::invalid_argument("field of view must be positive");
  for (const auto& s : samples_) total_length_m_ += s.length_m;
  if (samples_.empty()) return;
  Eigen::AlignedBox2d box;
  for (const auto& s : samples_) box.extend(s.position);
  cell_m_ = std::isfinite(sensor.range_m) ? std::max(sensor.range_m, 0.1)
                                          : std::max(box.sizes().maxCoeff(), 1.0);
  grid_origin_ = box.min();
  grid_w_ = static_cast<int>(box.sizes().x() / cell_m_) + 1;
  grid_h_ = static_cast<int>(box.sizes().y() / cell_m_) + 1;
  buckets_.resize(static_cast<std::size_t>(grid_w_) * static_cast<std::size_t>(grid_h_));
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Point2 q = (samples_[i].position - grid_origin_) / cell_m_;
    const int x = std::clamp(static_cast<int>(q.x()), 0, grid_w_ - 1);
    const int y = std::clamp(static_cast<int>(q.y()), 0, grid_h_ - 1);
    buckets_[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w_) +
             static_cast<std::size_t>(x)]
        .push_back(i);
  }
}

std::vector<std::size_t> WallVisibility::seen_all_around(const Point2& position) const {
  std::vector<std::size_t> out;
  // The viewpoint's membership once, not once per sample.
  if (samples_.empty() || !visibility_->contains(position)) return out;
  const double r = sensor_.range_m;
  const double cos_limit = std::cos(sensor_.max_incidence_rad);
  const bool incidence = sensor_.max_incidence_rad < std::numbers::pi / 2.0;
  const Point2 q = (position - grid_origin_) / cell_m_;
  const int cx = static_cast<int>(std::floor(q.x()));
  const int cy = static_cast<int>(std::floor(q.y()));
  for (int y = std::max(0, cy - 1); y <= std::min(grid_h_ - 1, cy + 1); ++y) {
    for (int x = std::max(0, cx - 1); x <= std::min(grid_w_ - 1, cx + 1); ++x) {
      for (std::size_t i :
           buckets_[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w_) +
                    static_cast<std::size_t>(x)]) {
        const WallSample& s = samples_[i];
        const Point2 ray = position - s.position;  // from the wall towards the viewer
        const double dist = ray.norm();
        if (dist > r) continue;
        // Incidence angle theta between ray and wall normal: cos(theta) = ray . n / |ray|.
        if (incidence && ray.dot(s.normal) < cos_limit * dist) continue;
        if (!visibility_->visible_from_inside(position, s.position)) continue;
        out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool WallVisibility::in_fov(std::size_t index, const Point2& position, double heading_rad) const {
  if (all_around(sensor_)) return true;
  const Point2 d = samples_[index].position - position;
  return std::abs(wrap(std::atan2(d.y(), d.x()) - heading_rad)) <= 0.5 * sensor_.fov_rad;
}

bool WallVisibility::sees(const Point2& position, std::size_t index) const {
  const WallSample& s = samples_[index];
  const Point2 ray = position - s.position;
  const double dist = ray.norm();
  if (dist > sensor_.range_m) return false;
  if (sensor_.max_incidence_rad < std::numbers::pi / 2.0 &&
      ray.dot(s.normal) < std::cos(sensor_.max_incidence_rad) * dist)
    return false;
  return visibility_->visible(position, s.position);
}

std::vector<std::size_t> WallVisibility::seen(const ViewPose& pose) const {
  auto out = seen_all_around(pose.position);
  if (all_around(sensor_)) return out;
  std::erase_if(out, [&](std::size_t i) { return !in_fov(i, pose.position, pose.heading_rad); });
  return out;
}

std::vector<Point2> viewpoint_candidates(const geometry::PolygonWithHoles& free_region,
                                         const geometry::PolygonWithHoles& reachable,
                                         const ViewpointConfig& config) {
  if (reachable.outer.points.size() < 3) {
    if (!(config.candidate_spacing_m > 0.0))
      throw std::invalid_argument("candidate spacing must be positive");
    return {};
  }
  return viewpoint_candidates(
      free_region, geometry::bounding_box(reachable),
      [&](const Point2& p) { return geometry::contains(reachable, p); }, config);
}

std::vector<Point2> viewpoint_candidates(const geometry::PolygonWithHoles& free_region,
                                         const Eigen::AlignedBox2d& box,
                                         const InRegion& in_reachable,
                                         const ViewpointConfig& config) {
  if (!(config.candidate_spacing_m > 0.0))
    throw std::invalid_argument("candidate spacing must be positive");
  std::vector<Point2> out;
  if (box.isEmpty()) return out;
  const double s = config.candidate_spacing_m;
  const int nx = static_cast<int>(std::floor(box.sizes().x() / s)) + 1;
  const int ny = static_cast<int>(std::floor(box.sizes().y() / s)) + 1;
  // Centre the lattice in the box.
  const Point2 origin =
      box.min() + 0.5 * Point2(box.sizes().x() - (nx - 1) * s, box.sizes().y() - (ny - 1) * s);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const Point2 p = origin + s * Point2(x, y);
      if (in_reachable(p)) out.push_back(p);
    }
  if (!config.reflex_candidates) return out;
  std::vector<const geometry::Ring*> rings{&free_region.outer};
  for (const auto& h : free_region.holes) rings.push_back(&h);
  const double r = config.robot_radius_m;
  for (const auto* ring : rings) {
    const auto& p = ring->points;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 e1 = p[i] - p[(i + n - 1) % n];
      const Point2 e2 = p[(i + 1) % n] - p[i];
      if (e1.norm() <= 0.0 || e2.norm() <= 0.0) continue;
      // Free space on the left of both edges: a right turn is a reflex corner.
      if (e1.x() * e2.y() - e1.y() * e2.x() >= 0.0) continue;
      const Point2 bis = left_normal(e1.normalized()) + left_normal(e2.normalized());
      if (bis.norm() < 1e-9) continue;
      for (double f : {1.05, 1.5, 2.0, 3.0}) {
        const Point2 c = p[i] + (f * r + 0.02) * bis.normalized();
        if (in_reachable(c)) {
          out.push_back(c);
          break;
        }
      }
    }
  }
  return out;
}

namespace {

// Targeted candidates for the samples that `coverable` marks unseen; marks the
// samples each added candidate sees. Rays within +-75 deg of the sample's
// normal, distances from just past the robot radius out to the range.
struct SeenFrom {
  Point2 position;
  std::vector<std::size_t> samples;  // seen all around
};

std::vector<SeenFrom> sample_targeted_candidates(const WallVisibility& walls,
                                                 const InRegion& in_reachable,
                                                 const ViewpointConfig& config,
                                                 std::vector<bool>& coverable) {
  const double r = config.robot_radius_m;
  std::vector<double> distances;
  for (double d : {r + 0.05, r + 0.25, r + 0.5, 1.0, 1.5, 2.0, 3.0, 4.0})
    if (d < config.sensor.range_m) distances.push_back(d);
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<SeenFrom> out;
  const auto& samples = walls.samples();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (coverable[i]) continue;
    const WallSample& s = samples[i];
    bool found = false;
    for (double d : distances) {
      for (double a : {0.0, 20.0, -20.0, 40.0, -40.0, 60.0, -60.0, 75.0, -75.0}) {
        const Eigen::Rotation2Dd turn(a * kDeg);
        const Point2 c = s.position + d * (turn * s.normal);
        if (!in_reachable(c) || !walls.sees(c, i)) continue;
        out.push_back({c, walls.seen_all_around(c)});
        for (std::size_t j : out.back().samples) coverable[j] = true;
        found = true;
        break;
      }
      if (found) break;
    }
  }
  return out;
}

}  // namespace

ViewpointSelection select_viewpoints(const WallVisibility& walls, std::vector<Point2> candidates,
                                     const std::optional<Point2>& start,
                                     const ViewpointConfig& config,
                                     const geometry::PolygonWithHoles* reachable) {
  InRegion in_reachable;
  if (reachable != nullptr)
    in_reachable = [reachable](const Point2& p) { return geometry::contains(*reachable, p); };
  return select_viewpoints(walls, std::move(candidates), start, config, in_reachable);
}

ViewpointSelection select_viewpoints(const WallVisibility& walls, std::vector<Point2> candidates,
                                     const std::optional<Point2>& start,
                                     const ViewpointConfig& config, const InRegion& in_reachable) {
  ViewpointSelection result;
  result.samples = walls.samples();
  result.wall_length_m = walls.total_length_m();
  const std::size_t m = result.samples.size();
  result.coverable.assign(m, false);
  std::vector<bool> covered(m, false);
  if (start && all_around(config.sensor))
    for (std::size_t i : walls.seen_all_around(*start)) covered[i] = result.coverable[i] = true;

  const std::vector<double> headings = candidate_headings(config);
  std::vector<ViewPose> poses;
  std::vector<std::vector<std::uint32_t>> sets;
  std::vector<std::vector<std::size_t>> around_of;
  around_of.reserve(candidates.size());
  for (const Point2& c : candidates) {
    around_of.push_back(walls.seen_all_around(c));
    for (auto i : around_of.back()) result.coverable[i] = true;
  }
  if (in_reachable && config.sample_candidates) {
    auto extra = sample_targeted_candidates(walls, in_reachable, config, result.coverable);
    result.sample_candidates = extra.size();
    for (auto& seen : extra) {
      candidates.push_back(seen.position);
      around_of.push_back(std::move(seen.samples));
    }
  }
  result.candidates = candidates.size();
  for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
    const Point2& c = candidates[ci];
    const auto& around = around_of[ci];
    for (double h : headings) {
      std::vector<std::uint32_t> set;
      for (std::size_t i : around)
        if (walls.in_fov(i, c, h)) set.push_back(static_cast<std::uint32_t>(i));
      if (set.empty()) continue;
      for (auto i : set) result.coverable[i] = true;
      poses.push_back({c, h});
      sets.push_back(std::move(set));
    }
  }
  result.poses = poses.size();

  // Lazy greedy: a pose's gain only shrinks, so a popped gain that is still
  // current is the maximum.
  auto gain = [&](std::size_t k) {
    double g = 0.0;
    for (auto i : sets[k])
      if (!covered[i]) g += result.samples[i].length_m;
    return g;
  };
  using Item = std::pair<double, std::size_t>;
  auto worse = [](const Item& a, const Item& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  };
  std::priority_queue<Item, std::vector<Item>, decltype(worse)> queue(worse);
  for (std::size_t k = 0; k < sets.size(); ++k) queue.push({gain(k), k});
  std::vector<std::size_t> chosen;
  while (!queue.empty()) {
    const auto [g, k] = queue.top();
    queue.pop();
    if (g <= 0.0) break;
    const double now = gain(k);
    if (now < g) {
      if (now > 0.0) queue.push({now, k});
      continue;
    }
    chosen.push_back(k);
    for (auto i : sets[k]) covered[i] = true;
  }

  // Drop poses whose samples are all seen by other chosen poses (or the start).
  std::vector<int> count(m, 0);  // how many chosen poses (and the start) see each sample
  if (start && all_around(config.sensor))
    for (std::size_t i : walls.seen_all_around(*start)) count[i] += 1;
  for (std::size_t k : chosen)
    for (auto i : sets[k]) count[i] += 1;
  std::vector<bool> keep(chosen.size(), true);
  for (std::size_t c = chosen.size(); c-- > 0;) {
    const auto& set = sets[chosen[c]];
    if (std::all_of(set.begin(), set.end(), [&](auto i) { return count[i] >= 2; })) {
      keep[c] = false;
      for (auto i : set) count[i] -= 1;
    }
  }
  for (std::size_t c = 0; c < chosen.size(); ++c)
    if (keep[c]) result.viewpoints.push_back(poses[chosen[c]]);

  double coverable = 0.0;
  for (std::size_t i = 0; i < m; ++i)
    if (result.coverable[i]) coverable += result.samples[i].length_m;
  result.coverable_fraction = result.wall_length_m > 0.0 ? coverable / result.wall_length_m : 0.0;
  return result;
}

double seen_wall_fraction(const WallVisibility& walls, const std::vector<ViewPose>& poses) {
  std::vector<bool> seen(walls.samples().size(), false);
  for (const auto& p : poses)
    for (std::size_t i : walls.seen(p)) seen[i] = true;
  double length = 0.0;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (seen[i]) length += walls.samples()[i].length_m;
  return walls.total_length_m() > 0.0 ? length / walls.total_length_m() : 0.0;
}

std::vector<ViewPose> poses_along_path(const std::vector<Point2>& path, double step_m) {
  if (!(step_m > 0.0)) throw std::invalid_argument("step must be positive");
  std::vector<ViewPose> out;
  if (path.empty()) return out;
  double heading = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Point2 d = path[i + 1] - path[i];
    const double length = d.norm();
    if (length <= 0.0) continue;
    heading = std::atan2(d.y(), d.x());
    const auto k = static_cast<std::size_t>(std::ceil(length / step_m));
    for (std::size_t j = 0; j < k; ++j)
      out.push_back({path[i] + (static_cast<double>(j) / static_cast<double>(k)) * d, heading});
  }
  out.push_back({path.back(), heading});
  return out;
}

}  // namespace fpx::coverage

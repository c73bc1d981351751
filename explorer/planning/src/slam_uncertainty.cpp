#include "fpx/explorer/planning/slam_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace fpx::explorer {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// A landmark measured by this many keyframes is well observed: not a single
// noisy (maybe outlying) measurement.
constexpr std::size_t kWellObservedKeyframes = 2;

}  // namespace

void validate(const UncertaintyConfig& c) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  const auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  require(non_negative(c.yaw_lever_m), "uncertainty_yaw_lever_m must be >= 0");
  require(positive(c.landmark_range_m), "uncertainty_landmark_range_m must be > 0");
  require(positive(c.cell_m), "uncertainty_cell_m must be > 0");
  require(non_negative(c.seen_radius_m), "uncertainty_seen_radius_m must be >= 0");
  require(positive(c.reference_landmarks), "uncertainty_reference_landmarks must be > 0");
  require(positive(c.loop_range_m), "uncertainty_loop_range_m must be > 0");
  require(non_negative(c.loop_min_age_s), "uncertainty_loop_min_age_s must be >= 0");
  require(non_negative(c.revisit_min_sigma_m), "uncertainty_revisit_min_sigma_m must be >= 0");
  require(positive(c.loop_landmarks), "uncertainty_loop_landmarks must be > 0");
  require(positive(c.loop_sigma_m), "uncertainty_loop_sigma_m must be > 0");
  require(positive(c.loop_sigma_yaw_rad), "uncertainty_loop_sigma_yaw_rad must be > 0");
  require(non_negative(c.revisit_weight_m2), "uncertainty_revisit_weight_m2 must be >= 0");
  require(positive(c.active_sigma_m), "uncertainty_active_sigma_m must be > 0");
  require(c.active_exploration_share >= 0.0 && c.active_exploration_share <= 1.0,
          "uncertainty_active_exploration_share must lie in [0, 1]");
  require(c.refresh_keyframes >= 1, "uncertainty_refresh_keyframes must be >= 1");
  require(non_negative(c.tried_radius_m), "uncertainty_tried_radius_m must be >= 0");
}

UncertaintyModel::UncertaintyModel(const UncertaintyConfig& config, const DriftModel& drift)
    : config_(config), drift_(drift) {
  validate(config_);
  // The drift model's u^2 per metre and per radian with all landmarks tracked.
  const double L2 = config_.yaw_lever_m * config_.yaw_lever_m;
  const DriftModel& m = drift_;
  variance_per_m_ = m.sigma_position_per_sqrt_m * m.sigma_position_per_sqrt_m +
                    L2 * m.sigma_yaw_per_sqrt_m * m.sigma_yaw_per_sqrt_m;
  variance_per_rad_ = m.sigma_position_per_sqrt_rad * m.sigma_position_per_sqrt_rad +
                      L2 * m.sigma_yaw_per_sqrt_rad * m.sigma_yaw_per_sqrt_rad;
}

std::int64_t UncertaintyModel::key(double x, double y) const {
  const auto ix = static_cast<std::int64_t>(std::floor(x / config_.cell_m));
  const auto iy = static_cast<std::int64_t>(std::floor(y / config_.cell_m));
  return ix * 1000003 + iy;
}

void UncertaintyModel::variances_from(const SlamSnapshot& slam) {
  // Dijkstra from the gauge (keyframe 0) over the undirected graph, edge
  // weight w = sigma_x^2 + sigma_y^2 + L^2 sigma_yaw^2.
  const std::size_t n = slam.keyframe_positions.size();
  std::vector<std::vector<std::pair<std::uint32_t, double>>> adjacent(n);
  const double L2 = config_.yaw_lever_m * config_.yaw_lever_m;
  for (const PoseGraphEdge& e : slam.edges) {
    if (e.i >= n || e.j >= n) continue;
    const Eigen::Vector3d& s = e.sigma_translation;
    const double w = s.x() * s.x() + s.y() * s.y() + L2 * e.sigma_yaw * e.sigma_yaw;
    adjacent[e.i].push_back({e.j, w});
    adjacent[e.j].push_back({e.i, w});
  }
  variances_.assign(n, std::numeric_limits<double>::infinity());
  if (n == 0) return;
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  variances_[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [u2, k] = open.top();
    open.pop();
    if (u2 > variances_[k]) continue;
    for (const auto& [j, w] : adjacent[k])
      if (u2 + w < variances_[j]) {
        variances_[j] = u2 + w;
        open.push({variances_[j], j});
      }
  }
}

void UncertaintyModel::update(const SlamSnapshot& slam) {
  variances_from(slam);
  cells_.clear();
  seen_.clear();
  const std::size_t n = std::min(slam.keyframe_positions.size(), slam.keyframe_times.size());
  const std::size_t newest = n == 0 ? 0 : n - 1;
  const double now = n == 0 ? 0.0 : slam.keyframe_times[newest];
  for (const MappedLandmark& l : slam.landmarks) {
    Cell& c = cells_[key(l.p_W.x(), l.p_W.y())];
    ++c.landmarks;
    if (l.last_keyframe >= n || l.keyframes < kWellObservedKeyframes) continue;
    if (slam.keyframe_times[l.last_keyframe] > now - config_.loop_min_age_s) continue;
    const double anchor = std::min(variances_[l.first_keyframe], variances_[l.last_keyframe]);
    c.old_min_variance = c.old_landmarks == 0 ? anchor : std::min(c.old_min_variance, anchor);
    ++c.old_landmarks;
    c.old_sum += l.p_W.head<2>();
  }
  // Places with a known texture: the cells within seen_radius of a keyframe.
  const int reach = static_cast<int>(std::ceil(config_.seen_radius_m / config_.cell_m));
  for (const Eigen::Vector3d& p : slam.keyframe_positions)
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        if (std::hypot(dx, dy) * config_.cell_m <= config_.seen_radius_m + 1e-9)
          seen_.insert(key(p.x() + dx * config_.cell_m, p.y() + dy * config_.cell_m));
}

double UncertaintyModel::landmarks_within(const Eigen::Vector3d& p, double radius) const {
  // Cells whose centre lies within the radius.
  const int reach = static_cast<int>(std::ceil(radius / config_.cell_m));
  double n = 0.0;
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy) {
      if (std::hypot(dx, dy) * config_.cell_m > radius + 1e-9) continue;
      const auto it = cells_.find(key(p.x() + dx * config_.cell_m, p.y() + dy * config_.cell_m));
      if (it != cells_.end()) n += static_cast<double>(it->second.landmarks);
    }
  return n;
}

bool UncertaintyModel::seen(const Eigen::Vector3d& p) const {
  return seen_.count(key(p.x(), p.y())) > 0;
}

void UncertaintyModel::observe_tracking(const Eigen::Vector3d& p, std::size_t tracked) {
  tracked_sum_ += static_cast<double>(tracked);
  ++tracked_count_;
  const double around = landmarks_within(p, config_.landmark_range_m);
  if (around > 0.0) {
    view_share_sum_ += std::min(1.0, static_cast<double>(tracked) / around);
    ++view_share_count_;
  }
}

double UncertaintyModel::variance_now() const {
  return variances_.empty() ? 0.0 : variances_.back();
}

double UncertaintyModel::predicted_landmarks(const Eigen::Vector3d& p) const {
  // A place never near a keyframe: the run's mean tracking (nothing known yet:
  // reference_landmarks).
  if (!seen(p))
    return tracked_count_ > 0 ? tracked_sum_ / static_cast<double>(tracked_count_)
                              : config_.reference_landmarks;
  return view_share() * landmarks_within(p, config_.landmark_range_m);
}

double UncertaintyModel::view_share() const {
  // Learnt; a camera's field of view is about a quarter of the circle.
  return view_share_count_ > 0 ? view_share_sum_ / static_cast<double>(view_share_count_) : 0.25;
}

double UncertaintyModel::tracking_factor(double n) const {
  return 1.0 + drift_.few_landmarks_gain / std::max(1.0, n);
}

double UncertaintyModel::edge_variance(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                       double turn_rad) const {
  // u^2 = ((s_pd^2 + L^2 s_yd^2) d + (s_pr^2 + L^2 s_yr^2) theta) f^2 with the
  // tracking the worse of the middle and the end of the move predicts.
  const double n = std::min(predicted_landmarks(0.5 * (from + to)), predicted_landmarks(to));
  const double f = tracking_factor(n);
  return (variance_per_m_ * (to - from).norm() + variance_per_rad_ * std::abs(turn_rad)) * f * f;
}

double UncertaintyModel::reference_variance_per_s(double v_max) const {
  const double f = tracking_factor(config_.reference_landmarks);
  return variance_per_m_ * v_max * f * f;
}

Revisit UncertaintyModel::revisit(const Eigen::Vector3d& p,
                                  const std::vector<Eigen::Vector2d>& tried) const {
  const double u_now2 = variance_now();
  const double r = config_.loop_range_m;
  const int reach = static_cast<int>(std::ceil(r / config_.cell_m));
  double old = 0.0, anchor = std::numeric_limits<double>::infinity();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const double tried2 = config_.tried_radius_m * config_.tried_radius_m;
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy) {
      if (std::hypot(dx, dy) * config_.cell_m > r + 1e-9) continue;
      const auto it = cells_.find(key(p.x() + dx * config_.cell_m, p.y() + dy * config_.cell_m));
      if (it == cells_.end() || it->second.old_landmarks == 0) continue;
      const Cell& c = it->second;
      const Eigen::Vector2d centre = c.old_sum / static_cast<double>(c.old_landmarks);
      if (std::any_of(tried.begin(), tried.end(), [&](const Eigen::Vector2d& t) {
            return (t - centre).squaredNorm() < tried2;
          }))
        continue;
      old += static_cast<double>(c.old_landmarks);
      anchor = std::min(anchor, c.old_min_variance);
      sum += c.old_sum;
    }
  if (old <= 0.0 || u_now2 <= config_.revisit_min_sigma_m * config_.revisit_min_sigma_m) return {};
  const double p_close = std::min(1.0, view_share() * old / config_.loop_landmarks);
  const double s2 = config_.loop_sigma_m * config_.loop_sigma_m;
  const double L2 = config_.yaw_lever_m * config_.yaw_lever_m;
  const double u_loop2 = 2.0 * s2 + L2 * config_.loop_sigma_yaw_rad * config_.loop_sigma_yaw_rad;
  // The anchor's u_m^2 is shared with the agent's (the path from the gauge
  // to it): the closure puts the loop edge beside the path between them,
  // r^2 = u_now^2 - u_m^2 (the anchor taken as on the agent's own path), so
  //   u_post^2 = u_m^2 + r^2 u_loop^2 / (r^2 + u_loop^2).
  const double r2 = std::max(0.0, u_now2 - anchor);
  const double u_post2 = std::min(u_now2, anchor + r2 * u_loop2 / (r2 + u_loop2));
  const Eigen::Vector2d centroid = sum / old;
  Revisit out;
  out.removed_m = p_close * (std::sqrt(u_now2) - std::sqrt(u_post2));
  out.yaw_rad = std::atan2(centroid.y() - p.y(), centroid.x() - p.x());
  return out;
}

}  // namespace fpx::explorer

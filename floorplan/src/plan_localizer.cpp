#include "fpx/floorplan/plan_localizer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "fpx/geometry/visibility.hpp"
#include "gicp_match.hpp"

namespace fpx::floorplan {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// The localization region: the free space with the tall obstacles cut out
// as holes (they block the view and their outlines are walls to match).
geometry::PolygonWithHoles localization_region(const Plan& plan, double min_height) {
  geometry::PolygonWithHoles region = plan.free;
  const geometry::VisibilityComputer free_only(plan.free);
  for (const ObstacleFootprint& o : plan.obstacles) {
    if (o.height_m < min_height || o.footprint.points.size() < 3) continue;
    const bool inside =
        std::all_of(o.footprint.points.begin(), o.footprint.points.end(),
                    [&](const geometry::Point2& p) { return free_only.contains(p); });
    if (inside) region.holes.push_back(o.footprint);
  }
  geometry::normalize_orientation(region);
  return region;
}

// Smallest eigenvalue of the per-point information of (x, y, yaw) from
// point-to-wall residuals at `points` with wall normals `normals`:
// J = [n_x, n_y, n . perp(p - c)], c the camera position (yaw lever in metres).
double information_of(const std::vector<Eigen::Vector2d>& points,
                      const std::vector<Eigen::Vector2d>& normals, const Eigen::Vector2d& c) {
  if (points.empty()) return 0.0;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d& n = normals[k];
    const Eigen::Vector2d lever = points[k] - c;
    const Eigen::Vector3d J(n.x(), n.y(), n.dot(Eigen::Vector2d(-lever.y(), lever.x())));
    H += J * J.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(H / static_cast<double>(points.size()))
      .eigenvalues()(0);
}

// The source seen is one straight wall: the spread across its principal
// direction is below half a sample spacing.
bool is_a_line(const std::vector<Eigen::Vector2d>& points, double spacing) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const auto& p : points) C += (p - mean) * (p - mean).transpose();
  C /= static_cast<double>(points.size());
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(C).eigenvalues()(0);
  return !(smallest >= 0.25 * spacing * spacing);
}

}  // namespace

std::string to_string(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kAccepted:
      return "accepted";
    case LocalizationStatus::kNoWallsInView:
      return "no_walls_in_view";
    case LocalizationStatus::kTooFewPoints:
      return "too_few_points";
    case LocalizationStatus::kDegenerate:
      return "degenerate";
    case LocalizationStatus::kPoorFit:
      return "poor_fit";
    case LocalizationStatus::kImplausible:
      return "implausible";
  }
  return "unknown";
}

struct PlanLocalizer::Impl {
  geometry::VisibilityComputer visibility;
  std::vector<geometry::Segment2> walls;
  explicit Impl(const geometry::PolygonWithHoles& region)
      : visibility(region), walls(geometry::boundary_segments(region)) {}
};

PlanLocalizer::PlanLocalizer(const Plan& plan, const PlanLocalizerConfig& config)
    : config_(config) {
  if (!(config.spacing_m > 0.0) || !(config.range_m > 0.0) || !(config.fov_rad > 0.0) ||
      !(config.band_max_m > config.band_min_m))
    throw std::invalid_argument(
        "plan localizer: spacing, range, fov must be > 0 and the band non-empty");
  geometry::PolygonWithHoles region = localization_region(plan, config.obstacle_min_height_m);
  try {
    impl_ = std::make_unique<Impl>(region);
  } catch (const std::invalid_argument&) {
    impl_ = std::make_unique<Impl>(plan.free);  // obstacles overlap walls: plan walls only
  }
}

PlanLocalizer::~PlanLocalizer() = default;
PlanLocalizer::PlanLocalizer(PlanLocalizer&&) noexcept = default;
PlanLocalizer& PlanLocalizer::operator=(PlanLocalizer&&) noexcept = default;

std::vector<Eigen::Vector2d> PlanLocalizer::source_cloud(
    std::span<const Eigen::Vector3f> points_W) const {
  // Wall band, projection to z = 0, one point per spacing cell (the first).
  std::vector<Eigen::Vector2d> out;
  std::unordered_set<std::int64_t> cells;
  const double inv = 1.0 / config_.spacing_m;
  for (const Eigen::Vector3f& p : points_W) {
    if (!p.allFinite() || !(p.z() >= config_.band_min_m && p.z() <= config_.band_max_m)) continue;
    const auto i = static_cast<std::int64_t>(std::floor(p.x() * inv));
    const auto j = static_cast<std::int64_t>(std::floor(p.y() * inv));
    if (cells.insert((i << 32) ^ (j & 0xffffffff)).second) out.emplace_back(p.x(), p.y());
  }
  return out;
}

PlanLocalizer::Target PlanLocalizer::target_cloud(const Pose2& T_W_C) const {
  Target out;
  const geometry::Point2 c(T_W_C.x, T_W_C.y);
  if (!c.allFinite() || !std::isfinite(T_W_C.yaw)) return out;
  if (!impl_->visibility.contains(c)) return out;  // the prediction is inside a wall
  geometry::SectorConfig sector;
  sector.range_m = config_.range_m;
  sector.heading_rad = T_W_C.yaw;
  sector.fov_rad = config_.fov_rad + 2.0 * config_.fov_margin_rad;
  const std::vector<geometry::Ring> pieces = impl_->visibility.compute(c, sector);
  // Visible wall pieces: edges of the visibility region that lie on a wall
  // (the others are the sector's arc and the shadow edges).
  for (const geometry::Ring& ring : pieces)
    for (std::size_t k = 0; k < ring.points.size(); ++k) {
      const Eigen::Vector2d a = ring.points[k], b = ring.points[(k + 1) % ring.points.size()];
      const double length = (b - a).norm();
      if (length < 1e-9) continue;
      const auto wall = std::find_if(impl_->walls.begin(), impl_->walls.end(), [&](const auto& w) {
        return point_segment_distance(a, w) < 1e-6 && point_segment_distance(b, w) < 1e-6;
      });
      if (wall == impl_->walls.end()) continue;
      const Eigen::Vector2d d = (b - a) / length;
      Eigen::Vector2d n(-d.y(), d.x());
      if (n.dot(c - a) < 0.0) n = -n;  // facing the camera
      const int samples = std::max(1, static_cast<int>(std::floor(length / config_.spacing_m)));
      const double step = length / samples;
      for (int s = 0; s < samples; ++s) {
        out.points.push_back(a + (s + 0.5) * step * d);
        out.normals.push_back(n);
      }
    }
  return out;
}

LocalizationUpdate PlanLocalizer::localize(std::span<const Eigen::Vector3f> points_W,
                                           const Pose2& T_W_B_est, const Pose2& T_W_C_est) const {
  LocalizationUpdate u;
  u.T_W_B = T_W_B_est;
  const std::vector<Eigen::Vector2d> source = source_cloud(points_W);
  Target target = target_cloud(T_W_C_est);
  u.source_points = source.size();
  u.target_points = target.points.size();
  if (target.points.empty()) {
    u.status = LocalizationStatus::kNoWallsInView;
    return u;
  }
  if (source.size() < config_.min_points || target.points.size() < config_.min_points) {
    u.status = LocalizationStatus::kTooFewPoints;
    return u;
  }
  // The walls in view must constrain x, y and yaw before any matching: a
  // single flat wall (or a corridor seen along its axis) cannot, and GICP's
  // optimizer runs off along the free direction on such input.
  if (information_of(target.points, target.normals, {T_W_C_est.x, T_W_C_est.y}) <
          config_.min_information ||
      is_a_line(source, config_.spacing_m)) {
    u.status = LocalizationStatus::kDegenerate;
    return u;
  }
  // GICP, then the target again from the corrected camera pose (what is
  // visible changes with a metre of error), up to `refinements` rounds.
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  bool converged = false;
  for (int round = 0; round <= config_.refinements; ++round) {
    std::vector<Eigen::Vector2d> moved(source.size());
    for (std::size_t k = 0; k < source.size(); ++k)
      moved[k] = T.block<2, 2>(0, 0) * source[k] + T.block<2, 1>(0, 2);
    // Coarse to fine: the first round reaches across the whole prior error.
    const double reach = round == 0 ? config_.max_correspondence_m
                                    : std::max(0.25, 0.25 * config_.max_correspondence_m);
    // GICP needs correspondences within its reach in every iteration (with
    // none, PCL's optimizer divides by zero and its next search aborts on
    // NaN): a good share of the source must start within the reach.
    // First round: a quarter within the reach (the prior may be a metre
    // off); refinements: half within half the reach.
    const double share_reach = round == 0 ? reach : 0.5 * reach;
    const std::size_t share = round == 0 ? 4 : 2;
    std::size_t near = 0;
    for (const Eigen::Vector2d& p : moved)
      for (const Eigen::Vector2d& q : target.points)
        if ((p - q).squaredNorm() <= share_reach * share_reach) {
          ++near;
          break;
        }
    if (share * near < moved.size() || near < config_.min_points) {
      converged = false;
      break;
    }
    const detail::GicpResult g =
        detail::gicp_align(moved, target.points, config_.spacing_m, reach, config_.max_iterations);
    converged = g.converged && g.T.allFinite();
    if (!converged) break;  // a failed optimization (NaN) is no update
    T = g.T * T;
    if (!converged || round == config_.refinements) break;
    const Eigen::Vector2d c =
        T.block<2, 2>(0, 0) * Eigen::Vector2d(T_W_C_est.x, T_W_C_est.y) + T.block<2, 1>(0, 2);
    const double yaw = T_W_C_est.yaw + std::atan2(T(1, 0), T(0, 0));
    Target next = target_cloud({c.x(), c.y(), yaw});
    if (next.points.size() < config_.min_points) break;
    target = std::move(next);
  }
  u.target_points = target.points.size();
  const Eigen::Matrix2d R = T.block<2, 2>(0, 0);
  const Eigen::Vector2d t = T.block<2, 1>(0, 2);
  const double dyaw = std::atan2(R(1, 0), R(0, 0));

  // Fit: point-to-wall distance of each aligned source point to its nearest
  // target sample's wall; the information of (x, y, yaw) from the inliers
  // about the corrected camera position.
  const Eigen::Vector2d camera = R * Eigen::Vector2d(T_W_C_est.x, T_W_C_est.y) + t;
  std::vector<Eigen::Vector2d> inlier_points, inlier_normals;
  double sse = 0.0;
  for (const Eigen::Vector2d& p0 : source) {
    const Eigen::Vector2d p = R * p0 + t;
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < target.points.size(); ++k) {
      const double d2 = (target.points[k] - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = k;
      }
    }
    if (std::sqrt(best_d2) > config_.inlier_distance_m + config_.spacing_m) continue;
    const Eigen::Vector2d& n = target.normals[best];
    const double r = n.dot(p - target.points[best]);
    if (std::abs(r) > config_.inlier_distance_m) continue;
    sse += r * r;
    inlier_points.push_back(p);
    inlier_normals.push_back(n);
  }
  const std::size_t inliers = inlier_points.size();
  u.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(source.size());
  u.rmse_m = inliers > 0 ? std::sqrt(sse / static_cast<double>(inliers)) : 0.0;
  u.min_information = information_of(inlier_points, inlier_normals, camera);
  const Eigen::Vector2d body(T_W_B_est.x, T_W_B_est.y);
  const Eigen::Vector2d corrected = R * body + t;
  u.correction_m = (corrected - body).norm();
  u.correction_yaw_rad = std::abs(dyaw);
  if (!converged || inliers < config_.min_points ||
      u.inlier_fraction < config_.min_inlier_fraction || u.rmse_m > config_.max_rmse_m) {
    u.status = LocalizationStatus::kPoorFit;
  } else if (u.min_information < config_.min_information) {
    u.status = LocalizationStatus::kDegenerate;
  } else if (u.correction_m > config_.max_correction_m ||
             u.correction_yaw_rad > config_.max_correction_yaw_rad) {
    u.status = LocalizationStatus::kImplausible;
  } else {
    u.status = LocalizationStatus::kAccepted;
    u.T_W_B = {corrected.x(), corrected.y(), wrap(T_W_B_est.yaw + dyaw)};
  }
  return u;
}

bool LocalizationTrigger::due(const Pose2& T_W_B_est) {
  if (!armed_) return true;
  return std::hypot(T_W_B_est.x - last_.x, T_W_B_est.y - last_.y) >= distance_m ||
         std::abs(wrap(T_W_B_est.yaw - last_.yaw)) >= yaw_rad;
}

void LocalizationTrigger::reset(const Pose2& T_W_B_est) {
  armed_ = true;
  last_ = T_W_B_est;
}

}  // namespace fpx::floorplan

#include "fpx/coverage/tour_follower.hpp"

#include <limits>
#include <stdexcept>

namespace fpx::coverage {

TourFollower::TourFollower(std::vector<geometry::Point2> tour, const TourFollowerConfig& config)
    : tour_(std::move(tour)),
      config_(config),
      visited_(tour_.size(), false),
      remaining_(tour_.size()) {
  if (!(config.reach_radius_m >= 0.0) || !(config.retarget_distance_m >= 0.0))
    throw std::invalid_argument("tour follower radii must be >= 0");
}

std::size_t TourFollower::nearest_unvisited(const geometry::Point2& position) const {
  std::size_t best = tour_.size();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tour_.size(); ++i) {
    if (visited_[i]) continue;
    const double d = (tour_[i] - position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::optional<geometry::Point2> TourFollower::update(const geometry::Point2& position) {
  const double reach2 = config_.reach_radius_m * config_.reach_radius_m;
  for (std::size_t i = 0; i < tour_.size(); ++i)
    if (!visited_[i] && (tour_[i] - position).squaredNorm() <= reach2) {
      visited_[i] = true;
      --remaining_;
    }
  if (done()) return std::nullopt;
  const double limit = config_.retarget_distance_m;
  auto near = [&](std::size_t i) { return (tour_[i] - position).norm() <= limit; };
  if (!visited_[target_] && near(target_)) return tour_[target_];
  if (visited_[target_]) {
    // Reached: move on in tour order, skipping vertices already visited.
    std::size_t next = target_;
    for (std::size_t k = 1; k <= tour_.size(); ++k) {
      next = (target_ + k) % tour_.size();
      if (!visited_[next]) break;
    }
    // "the next vertex was already visited": tour order is broken, go nearest.
    const std::size_t immediate = (target_ + 1) % tour_.size();
    if (next == immediate && near(next)) {
      target_ = next;
      return tour_[target_];
    }
  }
  target_ = nearest_unvisited(position);
  return tour_[target_];
}

double TourFollower::distance_to_target(const geometry::Point2& point) const {
  return done() ? 0.0 : (tour_[target_] - point).norm();
}

std::optional<std::size_t> TourFollower::target_index() const {
  if (done()) return std::nullopt;
  return target_;
}

std::optional<geometry::Point2> TourFollower::target() const {
  if (done()) return std::nullopt;
  return tour_[target_];
}

}  // namespace fpx::coverage

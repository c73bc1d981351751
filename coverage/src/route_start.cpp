// Route start resolution and shared helpers.

#include <cmath>
#include <limits>
#include <sstream>

#include "fpx/coverage/route.hpp"
#include "fpx/geometry/offset.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::coverage {

const char* to_string(RouteMethod method) {
  return method == RouteMethod::kSeed ? "seed" : "visibility";
}

double polyline_length(const std::vector<geometry::Point2>& path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  return length;
}

RouteStart resolve_route_start(const floorplan::Plan& plan,
                               const std::optional<geometry::Point2>& requested,
                               double robot_radius_m) {
  RouteStart out;
  if (plan.free.outer.points.size() < 3 || geometry::area(plan.free) <= 0.0) {
    out.problem = "the plan has no free space";
    return out;
  }
  out.eroded = geometry::shrink(plan.free, robot_radius_m);
  out.robot_radius_m = robot_radius_m;
  const auto& regions = out.eroded;
  if (regions.empty()) {
    std::ostringstream msg;
    msg << "the plan has no free space at " << robot_radius_m
        << " m from the walls (robot radius too large)";
    out.problem = msg.str();
    return out;
  }
  auto in_regions = [&](const geometry::Point2& p) {
    for (const auto& r : regions)
      if (geometry::contains(r, p)) return true;
    return false;
  };
  if (requested) {
    std::ostringstream msg;
    msg << "start (" << requested->x() << ", " << requested->y() << ") ";
    if (!geometry::contains(plan.free, *requested)) {
      msg << "is not in the plan's free space (inside a wall or outside the plan)";
      out.problem = msg.str();
    } else if (!in_regions(*requested)) {
      msg << "is closer than the robot radius " << robot_radius_m << " m to a wall";
      out.problem = msg.str();
    } else {
      out.point = requested;
    }
    return out;
  }
  if (plan.start && in_regions(*plan.start)) {
    out.point = plan.start;
    return out;
  }
  std::size_t largest = 0;
  for (std::size_t i = 1; i < regions.size(); ++i)
    if (geometry::area(regions[i]) > geometry::area(regions[largest])) largest = i;
  const auto& region = regions[largest];
  const geometry::Point2 target =
      plan.start ? *plan.start : geometry::bounding_box(plan.free).center();
  const Eigen::AlignedBox2d box = geometry::bounding_box(region);
  constexpr double kPitch = 0.25;
  double best = std::numeric_limits<double>::infinity();
  for (double y = box.min().y() + 0.5 * kPitch; y < box.max().y(); y += kPitch)
    for (double x = box.min().x() + 0.5 * kPitch; x < box.max().x(); x += kPitch) {
      const geometry::Point2 p(x, y);
      const double d = (p - target).squaredNorm();
      if (d < best && geometry::contains(region, p)) {
        best = d;
        out.point = p;
      }
    }
  if (!out.point) out.problem = "no start point found in the free space";
  return out;
}

}  // namespace fpx::coverage

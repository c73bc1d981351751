#include "fpx/coverage/plan_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fpx::coverage {

namespace {

using geometry::Point2;
using geometry::Ring;

/// Sets mask cells whose centre is inside the rings (even-odd rule), one
/// scanline per row through the cell centres.
void fill_rings(const PlanGrid& g, const std::vector<const Ring*>& rings,
                std::vector<std::uint8_t>& mask) {
  std::vector<double> xs;
  for (int y = 0; y < g.height; ++y) {
    const double yc = g.origin.y() + g.resolution_m * (y + 0.5);
    xs.clear();
    for (const Ring* ring : rings) {
      const auto& p = ring->points;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Point2& a = p[i];
        const Point2& b = p[(i + 1) % p.size()];
        // Half-open rule (a.y <= yc < b.y or the reverse) counts each crossing once.
        if ((a.y() <= yc) != (b.y() <= yc))
          xs.push_back(a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells with centre x in [xs[k], xs[k+1]).
      const int x0 =
          std::max(0, static_cast<int>(std::ceil((xs[k] - g.origin.x()) / g.resolution_m - 0.5)));
      const int x1 = std::min(
          g.width - 1,
          static_cast<int>(std::ceil((xs[k + 1] - g.origin.x()) / g.resolution_m - 0.5)) - 1);
      for (int x = x0; x <= x1; ++x) mask[g.index(x, y)] = 1;
    }
  }
}

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Blocks cells whose centre is closer than `clearance` to segment [a, b].
void block_near_segment(PlanGrid& g, const Point2& a, const Point2& b, double clearance) {
  const double r = g.resolution_m;
  const int x0 = std::max(
      0, static_cast<int>(std::floor((std::min(a.x(), b.x()) - clearance - g.origin.x()) / r)));
  const int x1 = std::min(
      g.width - 1,
      static_cast<int>(std::floor((std::max(a.x(), b.x()) + clearance - g.origin.x()) / r)));
  const int y0 = std::max(
      0, static_cast<int>(std::floor((std::min(a.y(), b.y()) - clearance - g.origin.y()) / r)));
  const int y1 = std::min(
      g.height - 1,
      static_cast<int>(std::floor((std::max(a.y(), b.y()) + clearance - g.origin.y()) / r)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (point_segment_distance(g.center({x, y}), a, b) < clearance) g.blocked[g.index(x, y)] = 1;
}

void block_near_ring(PlanGrid& g, const Ring& ring, double clearance) {
  const auto& p = ring.points;
  for (std::size_t i = 0; i < p.size(); ++i)
    block_near_segment(g, p[i], p[(i + 1) % p.size()], clearance);
}

}  // namespace

geometry::GridCell PlanGrid::cell_of(const Point2& p) const {
  return {static_cast<int>(std::floor((p.x() - origin.x()) / resolution_m)),
          static_cast<int>(std::floor((p.y() - origin.y()) / resolution_m))};
}

Point2 PlanGrid::center(const geometry::GridCell& c) const {
  return origin + resolution_m * Point2(c.x + 0.5, c.y + 0.5);
}

std::size_t PlanGrid::free_cells() const {
  return static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), 0));
}

PlanGrid rasterize_plan(const floorplan::Plan& plan, const PlanGridConfig& config) {
  if (!(config.resolution_m > 0.0) || !std::isfinite(config.resolution_m))
    throw std::invalid_argument("grid resolution must be positive");
  if (!(config.clearance_m >= 0.0)) throw std::invalid_argument("clearance must be >= 0");
  PlanGrid g;
  g.resolution_m = config.resolution_m;
  if (plan.free.outer.points.size() < 3) return g;
  const Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  g.origin = box.min() - Point2::Constant(config.resolution_m);
  g.width = static_cast<int>(std::ceil(box.sizes().x() / config.resolution_m)) + 2;
  g.height = static_cast<int>(std::ceil(box.sizes().y() / config.resolution_m)) + 2;
  const std::size_t cells = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);

  std::vector<const Ring*> rings{&plan.free.outer};
  for (const Ring& h : plan.free.holes) rings.push_back(&h);
  std::vector<std::uint8_t> inside(cells, 0);
  fill_rings(g, rings, inside);
  g.blocked.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) g.blocked[i] = inside[i] ? 0 : 1;
  for (const Ring* ring : rings) block_near_ring(g, *ring, config.clearance_m);

  g.obstacle.assign(cells, 0);
  for (const auto& o : plan.obstacles) {
    if (o.footprint.points.size() < 3) continue;
    fill_rings(g, {&o.footprint}, g.obstacle);
    if (config.block_obstacles) block_near_ring(g, o.footprint, config.clearance_m);
  }
  if (config.block_obstacles)
    for (std::size_t i = 0; i < cells; ++i)
      if (g.obstacle[i]) g.blocked[i] = 1;
  return g;
}

}  // namespace fpx::coverage

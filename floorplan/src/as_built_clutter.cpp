// Clutter for the as-built world: furniture-like boxes standing against walls.

#include <algorithm>
#include <array>
#include <cmath>

#include "fpx/floorplan/as_built.hpp"
#include "fpx/geometry/portable_random.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan::as_built_steps {

namespace {

using geometry::Point2;
using geometry::Segment2;

constexpr double kWallGap = 0.01;  // gap between a box and its wall, keeps it strictly inside [m]
constexpr std::size_t kAttemptsPerBox = 100;  // rejection-sampling budget

using Box = std::array<Point2, 4>;  // CCW corners

double cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_cross(const Segment2& s, const Segment2& t) {
  const Point2 d = s.b - s.a, e = t.b - t.a;
  const double c1 = cross(d, t.a - s.a), c2 = cross(d, t.b - s.a);
  const double c3 = cross(e, s.a - t.a), c4 = cross(e, s.b - t.a);
  return c1 * c2 <= 0.0 && c3 * c4 <= 0.0 && (c1 != 0.0 || c2 != 0.0 || c3 != 0.0 || c4 != 0.0);
}

bool inside(const Box& box, const Point2& p) {
  for (std::size_t k = 0; k < 4; ++k)
    if (cross(box[(k + 1) % 4] - box[k], p - box[k]) < 0.0) return false;
  return true;
}

// Distance between a convex box and a segment: 0 when they meet, else the
// least of the endpoint-to-edge and corner-to-segment distances [m].
double distance(const Box& box, const Segment2& s) {
  if (inside(box, s.a) || inside(box, s.b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k) {
    const Segment2 edge{box[k], box[(k + 1) % 4]};
    if (segments_cross(edge, s)) return 0.0;
    best = std::min({best, geometry::point_segment_distance(s.a, edge),
                     geometry::point_segment_distance(s.b, edge),
                     geometry::point_segment_distance(box[k], s)});
  }
  return best;
}

double distance(const Box& box, const Point2& p) {
  if (inside(box, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k)
    best = std::min(best, geometry::point_segment_distance(p, {box[k], box[(k + 1) % 4]}));
  return best;
}

// The part of `s` in front of the wall line (h(x) = n.(x - origin) >= h0),
// or nullopt: what lies on or behind the wall the box stands against is not
// the box's passage.
std::optional<Segment2> in_front(const Segment2& s, const Point2& origin, const Point2& n,
                                 double h0) {
  const double ha = n.dot(s.a - origin) - h0, hb = n.dot(s.b - origin) - h0;
  if (ha < 0.0 && hb < 0.0) return std::nullopt;
  if (ha >= 0.0 && hb >= 0.0) return s;
  const Point2 cut = s.a + (ha / (ha - hb)) * (s.b - s.a);
  return ha >= 0.0 ? Segment2{s.a, cut} : Segment2{cut, s.b};
}

void add_ring_edges(const geometry::Ring& ring, std::vector<Segment2>& out) {
  const auto& p = ring.points;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p[i], p[(i + 1) % p.size()]});
}

struct Candidate {
  Box box;
  Point2 wall_origin, normal;
  double height_m = 0.0;
};

// One draw: a wall point by length, a footprint and a height (always five
// uniforms, so the stream does not depend on what gets rejected).
std::optional<Candidate> draw(const std::vector<Segment2>& walls,
                              const std::vector<double>& cumulative, const AsBuiltConfig& c,
                              std::mt19937_64& rng) {
  const double at = geometry::uniform01(rng) * cumulative.back();
  const double along = geometry::uniform01(rng);
  const double width = c.clutter_size_min_m +
                       geometry::uniform01(rng) * (c.clutter_size_max_m - c.clutter_size_min_m);
  const double depth = c.clutter_size_min_m +
                       geometry::uniform01(rng) * (c.clutter_size_max_m - c.clutter_size_min_m);
  const double height =
      c.clutter_height_min_m +
      geometry::uniform01(rng) * (c.clutter_height_max_m - c.clutter_height_min_m);
  const std::size_t k =
      std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin());
  const Segment2& w = walls[std::min(k, walls.size() - 1)];
  const double length = (w.b - w.a).norm();
  if (length < width) return std::nullopt;
  const Point2 u = (w.b - w.a) / length, n(-u.y(), u.x());  // n: into the free space
  const double s0 = along * (length - width);
  const Point2 back = w.a + s0 * u + kWallGap * n;
  Candidate cand{
      {back, back + width * u, back + width * u + depth * n, back + depth * n}, w.a, n, height};
  return cand;
}

bool acceptable(const Candidate& c, const geometry::PolygonWithHoles& free,
                const std::vector<ObstacleFootprint>& obstacles,
                const std::vector<Segment2>& boundaries, const Point2& start,
                const AsBuiltConfig& config) {
  for (const Point2& corner : c.box)
    if (!geometry::contains(free, corner)) return false;
  // A box clear of every obstacle edge could still stand inside a large one.
  const Point2 centre = 0.25 * (c.box[0] + c.box[1] + c.box[2] + c.box[3]);
  for (const ObstacleFootprint& o : obstacles)
    if (geometry::contains({o.footprint, {}}, centre)) return false;
  if (distance(c.box, start) < config.clutter_start_clearance_m) return false;
  for (const Segment2& s : boundaries) {
    const auto front = in_front(s, c.wall_origin, c.normal, 0.5 * kWallGap);
    if (front && distance(c.box, *front) < config.clutter_passage_m) return false;
  }
  return true;
}

}  // namespace

std::vector<ObstacleFootprint> place_clutter(const geometry::PolygonWithHoles& free,
                                             const std::vector<ObstacleFootprint>& obstacles,
                                             const Point2& start, const AsBuiltConfig& config,
                                             std::mt19937_64& rng) {
  // Expected count density * area, rounded stochastically: floor(x + U).
  const double expected = config.clutter_density_per_m2 * geometry::area(free);
  const auto count = static_cast<std::size_t>(std::floor(expected + geometry::uniform01(rng)));
  std::vector<ObstacleFootprint> placed;
  if (count == 0) return placed;
  const std::vector<Segment2> walls = geometry::boundary_segments(free);
  std::vector<double> cumulative;
  double total = 0.0;
  for (const Segment2& w : walls) cumulative.push_back(total += (w.b - w.a).norm());
  std::vector<Segment2> boundaries = walls;
  for (const ObstacleFootprint& o : obstacles) add_ring_edges(o.footprint, boundaries);
  for (std::size_t attempt = 0; attempt < kAttemptsPerBox * count && placed.size() < count;
       ++attempt) {
    const auto cand = draw(walls, cumulative, config, rng);
    if (!cand || !acceptable(*cand, free, obstacles, boundaries, start, config)) continue;
    ObstacleFootprint box;
    box.footprint.points.assign(cand->box.begin(), cand->box.end());
    box.height_m = cand->height_m;
    box.label = "clutter";
    add_ring_edges(box.footprint, boundaries);
    placed.push_back(std::move(box));
  }
  return placed;
}

}  // namespace fpx::floorplan::as_built_steps

// Geodesic shortest paths against analytic lengths, and against an independent
// O(n^3) oracle: all-pairs Floyd-Warshall over every polygon vertex with a
// brute-force exact segment test (Epeck intersections + midpoint containment).

#include "fpx/geometry/visibility_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <queue>
#include <random>
#include <stdexcept>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Ring rect(double x0, double y0, double x1, double y1, bool ccw = true) {
  Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) std::reverse(r.points.begin(), r.points.end());
  return r;
}

// The brute-force oracle: O(n) exact intersections per segment, no grid, no cones.
class Oracle {
 public:
  explicit Oracle(const PolygonWithHoles& region) : region_(cgal::to_cgal(region)) {
    for (const Segment2& s : boundary_segments(region))
      edges_.emplace_back(cgal::to_cgal(s.a), cgal::to_cgal(s.b));
  }

  bool inside(const cgal::Point& x) const {
    if (region_.outer_boundary().bounded_side(x) == CGAL::ON_UNBOUNDED_SIDE) return false;
    for (const auto& h : region_.holes())
      if (h.bounded_side(x) == CGAL::ON_BOUNDED_SIDE) return false;
    return true;
  }

  // Cut [a, b] at every boundary intersection; it is inside iff a, b and the
  // midpoint of every piece are.
  bool visible(const Point2& pa, const Point2& pb) const {
    const cgal::Point a = cgal::to_cgal(pa), b = cgal::to_cgal(pb);
    if (!inside(a) || !inside(b)) return false;
    if (a == b) return true;
    const cgal::Segment s(a, b);
    std::vector<cgal::Point> cuts{a, b};
    for (const cgal::Segment& e : edges_) {
      const auto hit = CGAL::intersection(s, e);
      if (!hit) continue;
      if (const auto* p = boost::get<cgal::Point>(&*hit)) cuts.push_back(*p);
      if (const auto* q = boost::get<cgal::Segment>(&*hit)) {
        cuts.push_back(q->source());
        cuts.push_back(q->target());
      }
    }
    std::sort(cuts.begin(), cuts.end(), [&](const cgal::Point& p, const cgal::Point& q) {
      return CGAL::compare_distance_to_point(a, p, q) == CGAL::SMALLER;
    });
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
      if (cuts[i] != cuts[i + 1] && !inside(CGAL::midpoint(cuts[i], cuts[i + 1]))) return false;
    return true;
  }

  // Floyd-Warshall over the polygon vertices plus `extra`; returns the
  // distance matrix indexed [vertices..., extra...].
  std::vector<std::vector<double>> all_pairs(const PolygonWithHoles& region,
                                             const std::vector<Point2>& extra) const {
    std::vector<Point2> pts = region.outer.points;
    for (const Ring& h : region.holes) pts.insert(pts.end(), h.points.begin(), h.points.end());
    pts.insert(pts.end(), extra.begin(), extra.end());
    const std::size_t n = pts.size();
    std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j)
        if (visible(pts[i], pts[j])) d[i][j] = d[j][i] = (pts[i] - pts[j]).norm();
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
    return d;
  }

 private:
  cgal::PolygonWithHoles region_;
  std::vector<cgal::Segment> edges_;
};

// Star-shaped outer ring with random radii and a few random convex holes.
PolygonWithHoles random_region(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int k = 10 + static_cast<int>(u(rng) * 8);
  std::vector<double> angles(k);
  for (double& a : angles) a = 2.0 * std::numbers::pi * u(rng);
  std::sort(angles.begin(), angles.end());
  PolygonWithHoles region;
  for (double a : angles) {
    const double r = 5.0 + 5.0 * u(rng);
    region.outer.points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  if (find_polygon_problem(region)) return random_region(rng);
  for (int attempt = 0; attempt < 40 && region.holes.size() < 6; ++attempt) {
    const int m = 3 + static_cast<int>(u(rng) * 3);
    const Point2 c(-6.0 + 12.0 * u(rng), -6.0 + 12.0 * u(rng));
    const double s = 0.4 + 1.2 * u(rng);
    const double phase = 2.0 * std::numbers::pi * u(rng);
    Ring hole;
    for (int i = m - 1; i >= 0; --i) {  // clockwise
      const double t = phase + 2.0 * std::numbers::pi * i / m;
      hole.points.emplace_back(c.x() + s * std::cos(t), c.y() + s * std::sin(t));
    }
    PolygonWithHoles candidate = region;
    candidate.holes.push_back(hole);
    if (!find_polygon_problem(candidate)) region = candidate;
  }
  return region;
}

Point2 random_free_point(const PolygonWithHoles& region, std::mt19937_64& rng) {
  const Eigen::AlignedBox2d box = bounding_box(region);
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()),
      uy(box.min().y(), box.max().y());
  for (;;) {
    const Point2 p(ux(rng), uy(rng));
    if (contains(region, p)) return p;
  }
}

void expect_valid_path(const Oracle& oracle, const GeodesicPath& path, const Point2& a,
                       const Point2& b) {
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_EQ(path.points.front(), a);
  EXPECT_EQ(path.points.back(), b);
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    EXPECT_TRUE(oracle.visible(path.points[i], path.points[i + 1]));
    length += (path.points[i + 1] - path.points[i]).norm();
  }
  EXPECT_NEAR(length, path.length_m, 1e-9);
}

TEST(VisibilityGraph, AroundASquareHole) {
  const PolygonWithHoles region{rect(0, 0, 10, 10), {rect(4, 4, 6, 6, false)}};
  const VisibilityGraph graph(region);
  EXPECT_EQ(graph.nodes().size(), 4u);  // the pillar's corners
  EXPECT_EQ(graph.edge_count(), 4u);    // its sides; diagonals cross it
  const GeodesicPath path = graph.shortest_path({1, 5}, {9, 5});
  // Via (4, 6) and (6, 6) (or mirrored): 2 sqrt(3^2 + 1^2) + 2.
  EXPECT_NEAR(path.length_m, 2.0 * std::sqrt(10.0) + 2.0, 1e-12);
  ASSERT_EQ(path.points.size(), 4u);
  EXPECT_EQ(path.points[1].x(), 4.0);
  EXPECT_EQ(path.points[2].x(), 6.0);
  EXPECT_EQ(path.points[1].y(), path.points[2].y());
  expect_valid_path(Oracle(region), path, {1, 5}, {9, 5});
}

TEST(VisibilityGraph, UShapedCorridor) {
  // U: two 2 m legs joined at the bottom; the tip of the inner wall is [2,4] x [1,4].
  const PolygonWithHoles u{Ring{{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 1}, {2, 1}, {2, 4}, {0, 4}}},
                           {}};
  const VisibilityGraph graph(u);
  EXPECT_EQ(graph.nodes().size(), 2u);  // (4, 1) and (2, 1)
  const GeodesicPath path = graph.shortest_path({1, 3}, {5, 3});
  // (1,3) -> (2,1) -> (4,1) -> (5,3): sqrt(5) + 2 + sqrt(5).
  EXPECT_NEAR(path.length_m, 2.0 * std::sqrt(5.0) + 2.0, 1e-12);
  EXPECT_EQ(path.points.size(), 4u);
  // Direct when visible.
  const GeodesicPath direct = graph.shortest_path({0.5, 0.5}, {5.5, 0.5});
  EXPECT_NEAR(direct.length_m, 5.0, 1e-15);
  EXPECT_EQ(direct.points.size(), 2u);
  // distances_from agrees with shortest_path.
  const auto d = graph.distances_from({1, 3}, {{5, 3}, {0.5, 0.5}, {9, 9}, {3, 3}});
  EXPECT_NEAR(d[0], path.length_m, 1e-12);
  EXPECT_NEAR(d[1], std::hypot(0.5, 2.5), 1e-12);
  EXPECT_EQ(d[2], kInf);  // outside
  EXPECT_EQ(d[3], kInf);  // inside the wall between the legs
}

TEST(VisibilityGraph, UnreachableQueries) {
  const PolygonWithHoles region{rect(0, 0, 10, 10), {rect(4, 4, 6, 6, false)}};
  const VisibilityGraph graph(region);
  EXPECT_FALSE(graph.shortest_path({-1, 5}, {9, 5}).reachable());
  EXPECT_EQ(graph.shortest_path({1, 5}, {5, 5}).length_m, kInf);
  EXPECT_TRUE(graph.shortest_path({4, 4}, {6, 6}).reachable());  // corner to corner
  EXPECT_NEAR(graph.shortest_path({4, 4}, {6, 6}).length_m, 4.0, 1e-12);
}

TEST(VisibilityGraph, MatchesAllPairsOracleOnRandomPolygons) {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 25; ++trial) {
    const PolygonWithHoles region = random_region(rng);
    const VisibilityGraph graph(region);
    const Oracle oracle(region);
    std::vector<Point2> queries;
    for (int k = 0; k < 6; ++k) queries.push_back(random_free_point(region, rng));
    const auto d = oracle.all_pairs(region, queries);
    const std::size_t base = vertex_count(region);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      std::vector<Point2> targets(queries.begin(), queries.end());
      targets.insert(targets.end(), region.outer.points.begin(), region.outer.points.end());
      const auto dist = graph.distances_from(queries[i], targets);
      for (std::size_t j = 0; j < queries.size(); ++j) {
        EXPECT_NEAR(dist[j], d[base + i][base + j], 1e-9) << "trial " << trial;
        const GeodesicPath path = graph.shortest_path(queries[i], queries[j]);
        EXPECT_NEAR(path.length_m, d[base + i][base + j], 1e-9) << "trial " << trial;
        if (i != j) expect_valid_path(oracle, path, queries[i], queries[j]);
      }
      for (std::size_t v = 0; v < region.outer.points.size(); ++v)
        EXPECT_NEAR(dist[queries.size() + v], d[base + i][v], 1e-9) << "trial " << trial;
    }
  }
}

TEST(VisibilityGraph, DegenerateCollinearPillars) {
  // Aligned pillars: many boundary vertices are collinear with each other, so
  // segments between them touch several walls. Every vertex pair and every
  // vertex-to-vertex geodesic is checked against the oracle.
  PolygonWithHoles region{rect(0, 0, 10, 10), {}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      region.holes.push_back(rect(2 + 3 * i, 2 + 3 * j, 3 + 3 * i, 3 + 3 * j, false));
  region.outer.points.insert(region.outer.points.begin() + 1, Point2(5, 0));  // a straight vertex
  const Oracle oracle(region);
  std::vector<Point2> pts = region.outer.points;
  for (const Ring& h : region.holes) pts.insert(pts.end(), h.points.begin(), h.points.end());
  pts.push_back({0.5, 5.0});
  pts.push_back({2.5, 4.0});  // on a gap line
  // Automatic grid, cells much smaller than the pillars, and a single cell.
  for (const double cell : {0.0, 0.07, 50.0}) {
    VisibilityGraphConfig config;
    config.grid_cell_m = cell;
    const VisibilityGraph graph(region, config);
    for (const Point2& a : pts)
      for (const Point2& b : pts)
        ASSERT_EQ(graph.visible(a, b), oracle.visible(a, b))
            << cell << ": " << a.transpose() << " " << b.transpose();
  }
  const VisibilityGraph graph(region);
  for (const Point2& a : pts)
    for (const Point2& b : pts)
      ASSERT_EQ(graph.visible(a, b), oracle.visible(a, b)) << a.transpose() << " " << b.transpose();
  const auto d = oracle.all_pairs(region, {{0.5, 5.0}, {2.5, 4.0}});
  for (std::size_t i = 0; i < pts.size(); i += 3) {
    const auto dist = graph.distances_from(pts[i], pts);
    for (std::size_t j = 0; j < pts.size(); ++j) {
      EXPECT_NEAR(dist[j], d[i][j], 1e-9) << i << " " << j;
      EXPECT_NEAR(graph.shortest_path(pts[i], pts[j]).length_m, d[i][j], 1e-9) << i << " " << j;
    }
  }
}

TEST(VisibilityGraph, AgreesWithFineGridDijkstra) {
  // Serpentine of three walls; 16-connected Dijkstra over 5 cm cell centres
  // that lie in the region. Its paths are at most 1 / cos(13.3 deg) = 2.8 %
  // longer than the true geodesic (largest gap between move directions is
  // 26.6 deg), and may cut a wall corner by under a cell.
  const PolygonWithHoles region{
      rect(0, 0, 10, 10),
      {rect(2, 0.5, 2.3, 8, false), rect(5, 2, 5.3, 9.5, false), rect(7.5, 0.5, 7.8, 8, false)}};
  const VisibilityGraph graph(region);
  const double h = 0.05;
  const int n = 200;
  auto centre = [&](int i, int j) { return Point2((i + 0.5) * h, (j + 0.5) * h); };
  std::vector<char> free(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) free[j * n + i] = contains(region, centre(i, j));
  const Point2 a(1.025, 1.025);  // a cell centre
  const int start = 20 * n + 20;
  std::vector<double> dist(n * n, kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[start] = 0.0;
  queue.push({0.0, start});
  const int moves[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                            {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    const int i = c % n, j = c / n;
    for (const auto& m : moves) {
      const int ni = i + m[0], nj = j + m[1];
      if (ni < 0 || nj < 0 || ni >= n || nj >= n || !free[nj * n + ni]) continue;
      // Knight moves also need the two cells they pass between.
      if (std::abs(m[0]) + std::abs(m[1]) == 3 &&
          (!free[(j + m[1] / 2) * n + i + m[0] / 2] ||
           !free[(j + (m[1] - m[1] / 2)) * n + i + (m[0] - m[0] / 2)]))
        continue;
      const double nd = d + h * std::hypot(m[0], m[1]);
      if (nd < dist[nj * n + ni]) {
        dist[nj * n + ni] = nd;
        queue.push({nd, nj * n + ni});
      }
    }
  }
  std::vector<Point2> targets;
  std::vector<double> grid;
  for (const auto& [i, j] :
       std::vector<std::pair<int, int>>{{180, 180}, {70, 100}, {120, 20}, {170, 100}, {20, 190}}) {
    targets.push_back(centre(i, j));
    grid.push_back(dist[j * n + i]);
  }
  const auto exact = graph.distances_from(a, targets);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    std::printf("target %zu: geodesic %.4f m, grid %.4f m\n", t, exact[t], grid[t]);
    EXPECT_LE(exact[t], grid[t] + 2.0 * h) << t;
    EXPECT_GE(exact[t] * 1.028 + 2.0 * h, grid[t]) << t;
    // All but the last target are behind walls: a real detour.
    if (t + 1 < targets.size()) {
      EXPECT_GT(exact[t], (targets[t] - a).norm() + 0.1) << t;
    }
  }
}

TEST(VisibilityGraph, RobotRadiusErodesTheRegion) {
  const PolygonWithHoles region{rect(0, 0, 10, 10), {rect(4, 4, 6, 6, false)}};
  VisibilityGraphConfig config;
  config.robot_radius_m = 0.5;
  const VisibilityGraph graph(region, config);
  ASSERT_EQ(graph.regions().size(), 1u);
  // The pillar grows (mitred) to [3.5, 6.5]^2: 2 sqrt(2.5^2 + 1.5^2) + 3.
  EXPECT_NEAR(graph.shortest_path({1, 5}, {9, 5}).length_m, 2.0 * std::sqrt(8.5) + 3.0, 1e-9);
  EXPECT_FALSE(graph.shortest_path({0.2, 5}, {9, 5}).reachable());  // too close to the wall
}

TEST(VisibilityGraph, RobotRadiusSplitsComponents) {
  // Two 4 x 4 rooms joined by a 0.6 m wide corridor: a 0.5 m robot cannot pass.
  const PolygonWithHoles dumbbell{Ring{{{0, 0},
                                        {4, 0},
                                        {4, 1.7},
                                        {6, 1.7},
                                        {6, 0},
                                        {10, 0},
                                        {10, 4},
                                        {6, 4},
                                        {6, 2.3},
                                        {4, 2.3},
                                        {4, 4},
                                        {0, 4}}},
                                  {}};
  EXPECT_NEAR(VisibilityGraph(dumbbell).shortest_path({1, 2}, {9, 2}).length_m, 8.0, 1e-12);
  VisibilityGraphConfig config;
  config.robot_radius_m = 0.5;
  const VisibilityGraph graph(dumbbell, config);
  EXPECT_EQ(graph.regions().size(), 2u);
  EXPECT_FALSE(graph.shortest_path({1, 2}, {9, 2}).reachable());
  EXPECT_NEAR(graph.shortest_path({1, 1}, {3, 3}).length_m, std::sqrt(8.0), 1e-12);
  EXPECT_EQ(graph.distances_from({1, 2}, {{9, 2}})[0], kInf);
}

TEST(VisibilityGraph, RejectsBadInput) {
  EXPECT_THROW(VisibilityGraph(PolygonWithHoles{rect(0, 0, 1, 1, false), {}}),
               std::invalid_argument);
  VisibilityGraphConfig config;
  config.robot_radius_m = -1.0;
  EXPECT_THROW(VisibilityGraph(PolygonWithHoles{rect(0, 0, 1, 1), {}}, config),
               std::invalid_argument);
}

}  // namespace
}  // namespace fpx::geometry

// Clutter boxes of the as-built world, checked independently of how they
// were placed: point samples inside free space and off the start, and a
// passability raster that must keep as many connected pieces as without them.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <ostream>

#include "fpx/floorplan/as_built.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

using geometry::Point2;

bool in_ring(const geometry::Ring& ring, const Point2& p) {
  return geometry::contains({ring, {}}, p);
}

std::vector<const ObstacleFootprint*> clutter(const Plan& plan) {
  std::vector<const ObstacleFootprint*> out;
  for (const auto& o : plan.obstacles)
    if (o.label == "clutter") out.push_back(&o);
  return out;
}

// 4-connected pieces of the cells a disc of radius r fits in (centre free,
// in no obstacle, at least r from every wall and obstacle edge).
std::size_t passable_pieces(const Plan& plan, double cell, double r) {
  std::vector<geometry::Segment2> edges = geometry::boundary_segments(plan.free);
  for (const auto& o : plan.obstacles)
    for (std::size_t i = 0; i < o.footprint.points.size(); ++i)
      edges.push_back(
          {o.footprint.points[i], o.footprint.points[(i + 1) % o.footprint.points.size()]});
  const Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  const int nx = int(box.sizes().x() / cell), ny = int(box.sizes().y() / cell);
  std::vector<char> ok(std::size_t(nx * ny), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Point2 p = box.min() + cell * Point2(i + 0.5, j + 0.5);
      if (!geometry::contains(plan.free, p)) continue;
      if (std::any_of(plan.obstacles.begin(), plan.obstacles.end(),
                      [&](const auto& o) { return in_ring(o.footprint, p); }))
        continue;
      ok[std::size_t(j * nx + i)] = std::all_of(edges.begin(), edges.end(), [&](const auto& e) {
        return geometry::point_segment_distance(p, e) >= r;
      });
    }
  std::size_t pieces = 0;
  for (std::size_t k = 0; k < ok.size(); ++k) {
    if (ok[k] != 1) continue;
    ++pieces;
    std::deque<std::size_t> queue{k};
    ok[k] = 2;
    while (!queue.empty()) {
      const int c = int(queue.front()), i = c % nx, j = c / nx;
      queue.pop_front();
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny || ok[std::size_t(b * nx + a)] != 1) continue;
        ok[std::size_t(b * nx + a)] = 2;
        queue.push_back(std::size_t(b * nx + a));
      }
    }
  }
  return pieces;
}

struct ClutterCase {
  const char* name;
  const char* environment;
  std::uint64_t seed;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const ClutterCase& c, std::ostream* os) { *os << c.name << " seed " << c.seed; }

class Clutter : public ::testing::TestWithParam<ClutterCase> {};

TEST_P(Clutter, InsideFreeSpaceOffTheStartAndPassable) {
  const EnvironmentPlan env = import_environment(GetParam().environment);
  const Point2 s = start_pose(env.environment, env.plan).position.head<2>();
  AsBuiltConfig c;
  c.clutter_density_per_m2 = 0.04;  // twice the default: more boxes to check
  std::mt19937_64 rng(GetParam().seed), same(GetParam().seed);
  const Plan built = as_built(env.plan, s, c, rng);
  const auto boxes = clutter(built);
  ASSERT_GE(boxes.size(), 5u);
  for (const ObstacleFootprint* box : boxes) {
    EXPECT_GE(box->height_m, c.clutter_height_min_m);
    EXPECT_LE(box->height_m, c.clutter_height_max_m);
    const auto& q = box->footprint.points;
    ASSERT_EQ(q.size(), 4u);
    for (int a = 0; a <= 10; ++a)
      for (int b = 0; b <= 10; ++b) {
        const Point2 p = q[0] + (a / 10.0) * (q[1] - q[0]) + (b / 10.0) * (q[3] - q[0]);
        ASSERT_TRUE(geometry::contains(built.free, p)) << p.transpose();
        ASSERT_GE((p - s).norm(), c.clutter_start_clearance_m - 1e-9);
        for (const auto& o : built.obstacles)
          if (&o != box && o.label != "clutter") {
            ASSERT_FALSE(in_ring(o.footprint, p));
          }
      }
  }
  // The same plan without the clutter (the other draws are separate streams).
  AsBuiltConfig bare = c;
  bare.clutter_density_per_m2 = 0.0;
  const Plan empty = as_built(env.plan, s, bare, same);
  EXPECT_EQ(empty.free.outer.points, built.free.outer.points);
  // A 0.7 m wide robot still gets everywhere it got before.
  EXPECT_EQ(passable_pieces(built, 0.15, 0.35), passable_pieces(empty, 0.15, 0.35));
}

INSTANTIATE_TEST_SUITE_P(AsBuilt, Clutter,
                         ::testing::Values(ClutterCase{"maze_seed1", "maze", 1},
                                           ClutterCase{"maze_seed2", "maze", 2},
                                           ClutterCase{"warehouse_seed1", "warehouse", 1}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fpx::floorplan

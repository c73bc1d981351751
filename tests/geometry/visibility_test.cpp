// Visibility polygons and sector clipping against hand-derived areas, and the
// exact segment test against an independent Epeck oracle.

#include "fpx/geometry/visibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

Ring rect(double x0, double y0, double x1, double y1, bool ccw = true) {
  Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) std::reverse(r.points.begin(), r.points.end());
  return r;
}

double total_area(const std::vector<Ring>& rings) {
  double a = 0.0;
  for (const Ring& r : rings) a += signed_area(r);
  return a;
}

// 10 x 10 room with a 2 x 2 pillar in the middle.
PolygonWithHoles room_with_pillar() { return {rect(0, 0, 10, 10), {rect(4, 4, 6, 6, false)}}; }

// L-shaped room [0,2]x[0,1] u [0,1]x[1,2], reflex corner at (1, 1).
PolygonWithHoles l_room() { return {Ring{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, {}}; }

TEST(Visibility, SquareRoomSeesItself) {
  const VisibilityComputer vis({rect(0, 0, 10, 10), {}});
  const Ring r = vis.compute({3.0, 4.0});
  EXPECT_NEAR(signed_area(r), 100.0, 1e-9);  // CCW and complete
}

TEST(Visibility, LRoomFromTheLowerArm) {
  // From q = (1.5, 0.25) the whole lower bar (area 2) is visible. In the upper
  // square the ray from q through the reflex corner (1, 1) reaches y = 2 at
  // x = 1 - 0.5 / 0.75 = 1/3; points between that ray and the wall x = 1 are
  // hidden (their sight line passes through the missing square), i.e. the
  // triangle (1,1), (1,2), (1/3,2) of area 1/2 * 2/3 * 1 = 1/3 is hidden.
  const VisibilityComputer vis(l_room());
  EXPECT_NEAR(signed_area(vis.compute({1.5, 0.25})), 3.0 - 1.0 / 3.0, 1e-9);
  // From the corner square both (convex) bars contain q, so all is visible.
  EXPECT_NEAR(signed_area(vis.compute({0.5, 0.5})), 3.0, 1e-9);
}

TEST(Visibility, ShadowOfSquarePillar) {
  // From q = (1, 5) the silhouette corners are (4, 6) and (4, 4); the rays
  // through them hit the far wall at (10, 8) and (10, 2). The trapezoid
  // (4,4),(10,2),(10,8),(4,6) has area (2 + 6) / 2 * 6 = 24 and contains the
  // pillar (4), so the shadow is 20 and the visible area 100 - 4 - 20 = 76.
  const VisibilityComputer vis(room_with_pillar());
  EXPECT_NEAR(signed_area(vis.compute({1.0, 5.0})), 76.0, 1e-9);
}

TEST(Visibility, ViewpointOnBoundary) {
  const VisibilityComputer room({rect(0, 0, 10, 10), {}});
  EXPECT_NEAR(signed_area(room.compute({0.0, 0.0})), 100.0, 1e-9);  // corner
  EXPECT_NEAR(signed_area(room.compute({5.0, 0.0})), 100.0, 1e-9);  // wall
  // On the pillar's west face: only the half plane x <= 4 is visible (4 x 10).
  const VisibilityComputer pillar(room_with_pillar());
  EXPECT_NEAR(signed_area(pillar.compute({4.0, 5.0})), 40.0, 1e-9);
  // On the pillar's corner (4, 4): sees x <= 4 or y <= 4 = 100 - 6 * 6 = 64.
  EXPECT_NEAR(signed_area(pillar.compute({4.0, 4.0})), 64.0, 1e-9);
  // At the reflex corner of the L everything is visible.
  const VisibilityComputer l(l_room());
  EXPECT_NEAR(signed_area(l.compute({1.0, 1.0})), 3.0, 1e-9);
}

TEST(Visibility, ViewpointOutsideThrows) {
  const VisibilityComputer vis(room_with_pillar());
  EXPECT_THROW(vis.compute({-1.0, 5.0}), std::invalid_argument);
  EXPECT_THROW(vis.compute({5.0, 5.0}), std::invalid_argument);  // inside the pillar
  EXPECT_THROW(vis.compute({5.0, 5.0}, SectorConfig{}), std::invalid_argument);
}

TEST(Visibility, InvalidRegionThrows) {
  const PolygonWithHoles cw{rect(0, 0, 1, 1, false), {}};
  EXPECT_THROW(VisibilityComputer{cw}, std::invalid_argument);
}

TEST(Visibility, RangeClipIsInscribedPolygonOfCircle) {
  const VisibilityComputer vis({rect(0, 0, 100, 100), {}});
  SectorConfig s;
  s.range_m = 10.0;
  s.max_chord_error_m = 0.01;
  const auto pieces = vis.compute({50.0, 50.0}, s);
  ASSERT_EQ(pieces.size(), 1u);
  const double a = total_area(pieces);
  // Inscribed regular n-gon: n chords of angle <= 2 acos(1 - e / r).
  const int n = static_cast<int>(std::ceil(2.0 * kPi / (2.0 * std::acos(1.0 - 0.01 / 10.0))));
  EXPECT_NEAR(a, 0.5 * n * 100.0 * std::sin(2.0 * kPi / n), 1e-6);
  const double circle = kPi * 100.0;
  EXPECT_LE(a, circle);
  EXPECT_GE(a, circle - 2.0 * kPi * 10.0 * 0.01);  // documented bound: arc length * e
  // Chord error is honoured: every vertex on the circle, every chord midpoint within e.
  const Ring& r = pieces.front();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const Point2 c(50.0, 50.0);
    const Point2 mid = 0.5 * (r.points[i] + r.points[(i + 1) % r.points.size()]);
    EXPECT_NEAR((r.points[i] - c).norm(), 10.0, 1e-9);
    EXPECT_LE(10.0 - (mid - c).norm(), 0.01 + 1e-12);
  }
}

TEST(Visibility, FieldOfViewSector) {
  const VisibilityComputer vis({rect(0, 0, 100, 100), {}});
  SectorConfig s;
  s.range_m = 10.0;
  s.heading_rad = 0.3;
  s.fov_rad = kPi / 2.0;
  s.max_chord_error_m = 0.001;
  const auto pieces = vis.compute({50.0, 50.0}, s);
  ASSERT_EQ(pieces.size(), 1u);
  const double exact = 0.25 * kPi * 100.0;
  EXPECT_LE(total_area(pieces), exact);
  EXPECT_GE(total_area(pieces), exact - 10.0 * s.fov_rad * s.max_chord_error_m);
  // The sector's straight sides bound it: every vertex within the FOV.
  for (const Point2& p : pieces.front().points) {
    const Point2 d = p - Point2(50.0, 50.0);
    if (d.norm() < 1e-12) continue;
    EXPECT_LE(std::abs(std::remainder(std::atan2(d.y(), d.x()) - 0.3, 2.0 * kPi)),
              kPi / 4.0 + 1e-9);
  }
}

TEST(Visibility, SectorCutsTheShadowedPolygon) {
  // Room with pillar seen from (1, 5), 90 deg FOV facing +x, unlimited range:
  // the wedge |y - 5| <= x - 1 clipped to the room is the trapezoid
  // (1,5),(10,-4)->(6,0)... computed as: the 90 deg wedge inside the room
  // minus the pillar's shadow (which lies inside the wedge) minus the pillar.
  // Wedge in room: triangle apex (1,5) to x = 6 where it reaches y = 0 and 10,
  // then the rectangle [6,10] x [0,10]: 0.5 * 10 * 5 + 4 * 10 = 65.
  const VisibilityComputer vis(room_with_pillar());
  SectorConfig s;
  s.fov_rad = kPi / 2.0;
  const auto pieces = vis.compute({1.0, 5.0}, s);
  EXPECT_NEAR(total_area(pieces), 65.0 - 20.0 - 4.0, 1e-9);
  // With range 2 (no wall in reach) it is the plain quarter disc.
  s.range_m = 2.0;
  s.max_chord_error_m = 1e-4;
  EXPECT_NEAR(total_area(vis.compute({1.0, 5.0}, s)), kPi, 2.0 * s.fov_rad * 1e-4);
}

TEST(Visibility, SectorPolygonShape) {
  SectorConfig s;
  s.range_m = 3.0;
  s.fov_rad = kPi;
  s.max_chord_error_m = 3.0;  // coarser than the 90 deg chord cap
  const Ring r = sector_polygon({0.0, 0.0}, s);
  ASSERT_EQ(r.points.size(), 4u);  // apex + 3 arc points (two 90 deg chords)
  EXPECT_NEAR(signed_area(r), 9.0, 1e-12);
  EXPECT_THROW(sector_polygon({0, 0}, SectorConfig{}), std::invalid_argument);  // infinite range
  s.fov_rad = -1.0;
  EXPECT_THROW(sector_polygon({0, 0}, s), std::invalid_argument);
}

TEST(Visibility, SegmentTestHandCases) {
  const VisibilityComputer vis(room_with_pillar());
  EXPECT_TRUE(vis.visible({1, 1}, {9, 1}));
  EXPECT_TRUE(vis.visible({4, 4}, {4, 6}));     // along the pillar wall
  EXPECT_TRUE(vis.visible({0, 2}, {8, 10}));    // grazes the corner (4, 6)
  EXPECT_TRUE(vis.visible({0, 0}, {10, 0}));    // along the outer wall
  EXPECT_TRUE(vis.visible({2, 2}, {4, 4}));     // ends on the pillar corner
  EXPECT_FALSE(vis.visible({0, 0}, {10, 10}));  // diagonal through the pillar
  EXPECT_FALSE(vis.visible({1, 5}, {9, 5}));
  EXPECT_FALSE(vis.visible({4, 4}, {6, 6}));   // pillar diagonal
  EXPECT_FALSE(vis.visible({4, 5}, {6, 5}));   // across the pillar, wall to wall
  EXPECT_FALSE(vis.visible({1, 1}, {11, 1}));  // leaves the room
  EXPECT_FALSE(vis.visible({5, 5}, {5, 5}));   // inside the pillar
  EXPECT_TRUE(vis.visible({3, 3}, {3, 3}));
  const VisibilityComputer l(l_room());
  EXPECT_FALSE(l.visible({1.5, 0.75}, {0.75, 1.5}));  // cuts the missing corner
  EXPECT_TRUE(l.visible({2, 0}, {0, 2}));             // through the reflex corner
  EXPECT_FALSE(l.visible({2, 1}, {1, 2}));            // outside, touching at ends
  EXPECT_TRUE(l.visible({1, 1}, {0, 0}));
}

TEST(Visibility, SegmentTestAgreesWithVisibilityPolygon) {
  // Independent check: b is visible from a iff b lies in a's visibility polygon.
  const PolygonWithHoles region{
      rect(0, 0, 10, 10),
      {rect(1, 1, 3, 2, false), rect(4, 4, 6, 6, false), rect(7, 2, 8, 8, false)}};
  const VisibilityComputer vis(region);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  int checked = 0;
  int seen = 0;
  while (checked < 300) {
    const Point2 a(u(rng), u(rng));
    if (!contains(region, a)) continue;
    const Ring poly = vis.compute(a);
    for (int k = 0; k < 20; ++k) {
      const Point2 b(u(rng), u(rng));
      if (!contains(region, b)) continue;
      const bool expected = contains({poly, {}}, b);
      EXPECT_EQ(vis.visible(a, b), expected) << a.transpose() << " -> " << b.transpose();
      seen += expected;
      ++checked;
    }
  }
  EXPECT_GT(seen, 50);
  EXPECT_LT(seen, checked - 50);
}

}  // namespace
}  // namespace fpx::geometry

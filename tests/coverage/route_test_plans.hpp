#pragma once
// Small hand-made plans shared by the route tests.

#include "fpx/floorplan/plan.hpp"

namespace fpx::test {

inline geometry::Ring rect(double x0, double y0, double x1, double y1, bool ccw = true) {
  geometry::Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) r.points = {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return r;
}

/// A w x h room, optionally with square pillars (holes, CW) of side `s` at the given centres.
inline floorplan::Plan room(double w, double h, const std::vector<geometry::Point2>& pillars = {},
                            double s = 1.0) {
  floorplan::Plan plan;
  plan.free.outer = rect(0, 0, w, h);
  for (const auto& c : pillars)
    plan.free.holes.push_back(
        rect(c.x() - s / 2, c.y() - s / 2, c.x() + s / 2, c.y() + s / 2, false));
  return plan;
}

/// Two 6 x 6 m rooms joined by a 1.2 m wide, 4 m long corridor (a U-free dumbbell).
inline floorplan::Plan two_rooms() {
  floorplan::Plan plan;
  plan.free.outer.points = {{0, 0},  {6, 0},  {6, 2.4},  {10, 2.4}, {10, 0}, {16, 0},
                            {16, 6}, {10, 6}, {10, 3.6}, {6, 3.6},  {6, 6},  {0, 6}};
  return plan;
}

}  // namespace fpx::test

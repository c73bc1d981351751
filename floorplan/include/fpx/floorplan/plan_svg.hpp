#pragma once
// SVG drawing of a plan: free space white on grey, walls black, other
// regions pale, obstacles orange with their heights, start green, a 1-2-5
// scale bar and a title. Drawn in metres with y up.

#include <string>
#include <vector>

#include "fpx/floorplan/plan.hpp"

namespace fpx::floorplan {

/// A path drawn over the plan (a trajectory's x, y), with a legend entry.
struct SvgPolyline {
  std::vector<geometry::Point2> points;  ///< [m]
  std::string colour = "#1f77b4";        ///< SVG colour
  std::string label;                     ///< legend text (empty: not in the legend)
};

struct SvgStyle {
  double pixels_per_metre = 20.0;  ///< output scale of the drawing [px/m]
  double margin_m = 1.0;           ///< border around the plan [m]
  std::string title;               ///< drawn at the top; empty: the source file name
  std::vector<SvgPolyline> paths;  ///< drawn over the plan in order, listed in a legend
};

std::string plan_to_svg(const Plan& plan, const SvgStyle& style = {});
void write_plan_svg(const Plan& plan, const std::string& path, const SvgStyle& style = {});

}  // namespace fpx::floorplan

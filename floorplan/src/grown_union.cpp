#include "grown_union.hpp"

#include <CGAL/minkowski_sum_2.h>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

CgalPolygonSet grown_union(const std::vector<geometry::PolygonWithHoles>& polygons,
                           double tolerance_m, const std::string& what, const std::string& file) {
  using geometry::cgal::Point;
  geometry::cgal::Polygon square;
  const double t = tolerance_m;
  for (const auto& [x, y] : {std::pair{-t, -t}, {t, -t}, {t, t}, {-t, t}})
    square.push_back(Point(x, y));
  CgalPolygonSet set;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    geometry::PolygonWithHoles polygon = polygons[i];
    geometry::normalize_orientation(polygon);
    if (auto problem = geometry::find_polygon_problem(polygon))
      throw geometry::InputError(file, what + " " + std::to_string(i) + ": " + *problem);
    const geometry::cgal::PolygonWithHoles exact = geometry::cgal::to_cgal(polygon);
    set.join(t > 0.0 ? CGAL::minkowski_sum_2(exact, square) : exact);
  }
  return set;
}

}  // namespace fpx::floorplan

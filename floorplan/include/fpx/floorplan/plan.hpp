#pragma once
// A floor plan: the free region reachable from the start, what else was
// found, raised obstacles, and where it came from. Every later module reads
// this type (coverage, render via the extruded mesh, explorer, evaluation).

#include <optional>
#include <string>
#include <vector>

#include "fpx/floorplan/vector_input.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct PlanSource {
  std::string format;              ///< ros, image, houseexpo, dxf, geojson, plan
  std::string path;                ///< the file it was imported from
  double resolution_m = 0.0;       ///< grid resolution for raster inputs [m]; 0 for vector inputs
  std::vector<std::string> notes;  ///< what the importer decided (units, removed pinches, ...)
};

struct Plan {
  static constexpr int kFormatVersion = 1;

  geometry::PolygonWithHoles free;  ///< the plan: free space reachable from the start [m]
  std::vector<geometry::PolygonWithHoles>
      other_regions;                         ///< free regions not connected to the start [m]
  std::vector<ObstacleFootprint> obstacles;  ///< raised obstacles inside the free space (shelves)
  std::vector<LabelledBox> rooms;            ///< room labels, informative
  std::optional<geometry::Point2> start;     ///< start point used to pick the region [m]
  PlanSource source;
};

/// Summary figures of a plan (what `fpx info` prints).
struct PlanSummary {
  double free_area_m2 = 0.0;           ///< all free space kept: the plan plus other regions [m^2]
  double reachable_area_m2 = 0.0;      ///< the plan's region, reachable from the start [m^2]
  double other_regions_area_m2 = 0.0;  ///< regions not connected to the start [m^2]
  double wall_length_m = 0.0;          ///< boundary length of the free region (outer + holes)
  Eigen::AlignedBox2d bbox;
  std::size_t polygons = 0;  ///< polygons in the plan (1) plus other regions
  std::size_t holes = 0;     ///< holes of the plan's free region
  std::size_t vertices = 0;  ///< vertices of the plan's free region
  std::size_t obstacles = 0;
};

PlanSummary summarize(const Plan& plan);

struct RegionSelection {
  std::optional<geometry::Point2>
      start;  ///< the plan is the region containing this point [m]; default: largest
  /// Other regions too narrow to hold a disc of this diameter are dropped
  /// (wall interiors of double-line CAD walls, speckles of SLAM maps) [m].
  double min_other_region_width_m = 0.3;
};

/// Picks the region containing `selection.start` (exact point location) or,
/// without a start, the largest; the rest become other_regions unless too
/// narrow. Throws InputError(file) when the start lies in no region.
Plan assemble_plan(std::vector<geometry::PolygonWithHoles> regions,
                   const RegionSelection& selection, const std::string& file);

}  // namespace fpx::floorplan

#pragma once
// Exact visibility polygons inside a polygon with holes (CGAL
// Triangular_expansion_visibility_2 on an Epeck arrangement), optionally cut
// to a sensor's range and field of view with CGAL Boolean set operations.

#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// A sensor footprint: a circular sector around the viewpoint.
struct SectorConfig {
  double range_m = std::numeric_limits<double>::infinity();  // max range [m]; inf = unlimited
  double heading_rad = 0.0;                 // direction of the FOV centre, CCW from +x [rad]
  double fov_rad = 2.0 * std::numbers::pi;  // full opening angle [rad]; >= 2 pi = all around
  // The arc is replaced by an inscribed polygon whose chords deviate from the
  // circle by at most this sagitta [m]: chord angle <= 2 acos(1 - e / r).
  // The polygon lies inside the true sector, so the clipped area is at most
  // (arc length * e) smaller than the exact one and never larger.
  double max_chord_error_m = 0.01;
};

/// The polygon approximating SectorConfig around `center` (CCW): the apex
/// `center` followed by the arc vertices, or only arc vertices when fov >= 2 pi.
/// Arc vertices lie exactly on the circle (up to double rounding).
Ring sector_polygon(const Point2& center, const SectorConfig& sector);

/// Visibility queries in one fixed free region. The CGAL arrangement of the
/// boundary, its triangulation and a point-location structure are built once
/// in the constructor. Not safe for concurrent calls on one instance (CGAL's
/// visibility object keeps scratch state); use one instance per thread.
class VisibilityComputer {
 public:
  /// Throws std::invalid_argument when `free_region` is not a valid polygon with
  /// holes (see find_polygon_problem).
  explicit VisibilityComputer(const PolygonWithHoles& free_region);
  ~VisibilityComputer();
  VisibilityComputer(VisibilityComputer&&) noexcept;
  VisibilityComputer& operator=(VisibilityComputer&&) noexcept;

  /// The exact visibility polygon of `viewpoint` (CCW, needles removed),
  /// coordinates rounded to double. A viewpoint on the boundary (edge or
  /// vertex) is allowed and sees into the free side. Throws
  /// std::invalid_argument when the viewpoint lies outside the closed free region.
  Ring compute(const Point2& viewpoint) const;

  /// The visibility polygon intersected with the sensor sector (regularized
  /// Boolean intersection, exact). May be empty or split into several pieces
  /// when the sector cuts the polygon; pieces have no holes (the intersection of
  /// two sets star-shaped about the viewpoint is star-shaped).
  std::vector<Ring> compute(const Point2& viewpoint, const SectorConfig& sector) const;

  /// Exact: the closed segment [a, b] lies in the closed free region.
  bool visible(const Point2& a, const Point2& b) const;

  /// Exact: p lies in the closed free region.
  bool contains(const Point2& p) const;

  /// Exact: [a, b] lies in the closed free region, given that a does (the
  /// caller checked contains(a) once for many segments from a).
  bool visible_from_inside(const Point2& a, const Point2& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpx::geometry

#pragma once
// The exact union of many polygons, kept in square tiles so that each join
// only touches a bounded amount of earlier geometry (a single growing
// Polygon_set_2 makes every join cost O(size of the whole union)). Tile edges
// are exact doubles shared by neighbours, so the final merge of the tiles
// (one aggregated, divide-and-conquer join) is the exact union.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage::detail {

class TileUnion {
 public:
  /// Tiles of `tile_m` cover the bounding box of `region` (with a small
  /// margin). The pieces added later must lie inside `region`: a tile whose
  /// union already has the area of region ∩ tile is full and later pieces skip
  /// it (the union cannot grow there), which is what keeps long trajectories
  /// through already-seen space cheap.
  TileUnion(const geometry::PolygonWithHoles& region, double tile_m);
  ~TileUnion();
  TileUnion(TileUnion&&) noexcept;
  TileUnion& operator=(TileUnion&&) noexcept;

  /// Joins the pieces (simple rings, interiors disjoint or not) into the union
  /// and returns the area added [m^2]. Rings that are not simple after rounding
  /// to double are skipped and counted in skipped().
  double add(const std::vector<geometry::Ring>& pieces);

  double area() const;  ///< area of the union [m^2]
  std::size_t skipped() const;
  std::size_t full_tiles() const;  ///< tiles whose union equals region ∩ tile

  /// The union as polygons with holes (exact, rounded to double).
  std::vector<geometry::PolygonWithHoles> merged() const;
  /// region minus the union (exact, rounded to double).
  std::vector<geometry::PolygonWithHoles> subtract_from(
      const geometry::PolygonWithHoles& region) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpx::coverage::detail

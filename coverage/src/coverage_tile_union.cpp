#include "coverage_tile_union.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fpx/geometry/cgal_types.hpp"

namespace fpx::coverage::detail {

namespace {

using Kernel = geometry::cgal::Kernel;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using CPolygon = geometry::cgal::Polygon;
using CPolygonWithHoles = geometry::cgal::PolygonWithHoles;

// Area of a polygon set read straight off its arrangement: the shoelace sum
// over the boundary cycles of every contained face, A = 1/2 sum x_i y_{i+1} -
// x_{i+1} y_i, outer cycles CCW (+) and inner cycles CW (-). The vertices are
// exact points taken to double, so this is the exact area up to rounding,
// without copying the set into polygons (the copy dominated the join cost).
double set_area(const PolygonSet& set) {
  const auto& arrangement = set.arrangement();
  double twice = 0.0;
  auto cycle = [&](auto first) {
    auto h = first;
    do {
      const auto& p = h->source()->point();
      const auto& q = h->target()->point();
      twice += CGAL::to_double(p.x()) * CGAL::to_double(q.y()) -
               CGAL::to_double(q.x()) * CGAL::to_double(p.y());
    } while (++h != first);
  };
  for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f) {
    if (!f->contained()) continue;
    if (!f->is_unbounded()) cycle(f->outer_ccb());
    for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) cycle(*inner);
  }
  return 0.5 * twice;
}

std::vector<geometry::PolygonWithHoles> to_polygons(const PolygonSet& set) {
  std::vector<CPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<geometry::PolygonWithHoles> out;
  out.reserve(parts.size());
  for (const auto& p : parts) out.push_back(geometry::cgal::to_polygon(p));
  return out;
}

// A CCW simple CGAL polygon from a rounded ring, or nothing.
std::optional<CPolygon> clean_polygon(const geometry::Ring& ring) {
  CPolygon polygon;
  for (const auto& p : ring.points) {
    const auto q = geometry::cgal::to_cgal(p);
    if (polygon.is_empty() || q != *(polygon.vertices_end() - 1)) polygon.push_back(q);
  }
  while (polygon.size() > 1 && *polygon.vertices_begin() == *(polygon.vertices_end() - 1))
    polygon.erase(polygon.vertices_end() - 1);
  if (polygon.size() < 3 || !polygon.is_simple()) return std::nullopt;
  const auto orientation = polygon.orientation();
  if (orientation == CGAL::COLLINEAR) return std::nullopt;
  if (orientation == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

}  // namespace

struct TileUnion::Impl {
  double x0 = 0.0, y0 = 0.0, size = 1.0;
  int nx = 1, ny = 1;
  std::vector<PolygonSet> tiles;
  std::vector<double> areas;
  std::vector<double> capacity;  // area of region ∩ tile [m^2]
  std::vector<char> full;
  double total = 0.0;
  std::size_t skipped = 0;

  double tile_x(int i) const { return x0 + i * size; }
  double tile_y(int j) const { return y0 + j * size; }

  CPolygon tile_polygon(int i, int j) const {
    CPolygon box;
    const double a = tile_x(i), b = tile_x(i + 1), c = tile_y(j), d = tile_y(j + 1);
    box.push_back({a, c});
    box.push_back({b, c});
    box.push_back({b, d});
    box.push_back({a, d});
    return box;
  }

  int column(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - x0) / size)), 0, nx - 1);
  }
  int row(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - y0) / size)), 0, ny - 1);
  }
};

TileUnion::TileUnion(const geometry::PolygonWithHoles& region, double tile_m)
    : impl_(std::make_unique<Impl>()) {
  const Eigen::AlignedBox2d box = geometry::bounding_box(region);
  if (!(tile_m > 0.0)) throw std::invalid_argument("tile size must be > 0");
  Impl& m = *impl_;
  m.size = tile_m;
  m.x0 = std::floor(box.min().x()) - 1.0;
  m.y0 = std::floor(box.min().y()) - 1.0;
  m.nx = std::max(1, static_cast<int>(std::ceil((box.max().x() + 1.0 - m.x0) / tile_m)));
  m.ny = std::max(1, static_cast<int>(std::ceil((box.max().y() + 1.0 - m.y0) / tile_m)));
  m.tiles.resize(static_cast<std::size_t>(m.nx) * m.ny);
  m.areas.assign(m.tiles.size(), 0.0);
  m.full.assign(m.tiles.size(), 0);
  m.capacity.assign(m.tiles.size(), 0.0);
  PolygonSet whole(geometry::cgal::to_cgal(region));
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      PolygonSet part = whole;
      part.intersection(m.tile_polygon(i, j));
      const std::size_t k = static_cast<std::size_t>(j) * m.nx + i;
      m.capacity[k] = set_area(part);
      m.full[k] = m.capacity[k] <= 0.0;
    }
}

TileUnion::~TileUnion() = default;
TileUnion::TileUnion(TileUnion&&) noexcept = default;
TileUnion& TileUnion::operator=(TileUnion&&) noexcept = default;

double TileUnion::add(const std::vector<geometry::Ring>& pieces) {
  Impl& m = *impl_;
  // Per touched tile, the clipped pieces of this call, joined in one aggregated join.
  std::vector<std::vector<CPolygonWithHoles>> batch(m.tiles.size());
  std::vector<std::size_t> touched;
  auto put = [&](std::size_t k, CPolygonWithHoles p) {
    if (batch[k].empty()) touched.push_back(k);
    batch[k].push_back(std::move(p));
  };
  for (const auto& ring : pieces) {
    const auto polygon = clean_polygon(ring);
    if (!polygon) {
      ++m.skipped;
      continue;
    }
    const auto box = polygon->bbox();
    const int i0 = m.column(box.xmin()), i1 = m.column(box.xmax());
    const int j0 = m.row(box.ymin()), j1 = m.row(box.ymax());
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * m.nx + i;
        if (m.full[k]) continue;
        const bool inside = box.xmin() >= m.tile_x(i) && box.xmax() <= m.tile_x(i + 1) &&
                            box.ymin() >= m.tile_y(j) && box.ymax() <= m.tile_y(j + 1);
        if (inside) {
          put(k, CPolygonWithHoles(*polygon));
          continue;
        }
        std::vector<CPolygonWithHoles> clipped;
        CGAL::intersection(*polygon, m.tile_polygon(i, j), std::back_inserter(clipped));
        for (auto& c : clipped) put(k, std::move(c));
      }
  }
  double added = 0.0;
  for (const std::size_t k : touched) {
    PolygonSet& tile = m.tiles[k];
    if (batch[k].size() == 1)
      tile.join(batch[k].front());
    else
      tile.join(batch[k].begin(), batch[k].end());
    const double area = set_area(tile);
    added += area - m.areas[k];
    m.areas[k] = area;
    // Relative slack for the rounding of the pieces' vertices to double.
    if (area >= m.capacity[k] * (1.0 - 1e-9)) m.full[k] = 1;
  }
  m.total += added;
  return added;
}

double TileUnion::area() const { return impl_->total; }
std::size_t TileUnion::skipped() const { return impl_->skipped; }
std::size_t TileUnion::full_tiles() const {
  return static_cast<std::size_t>(std::count(impl_->full.begin(), impl_->full.end(), 1));
}

namespace {

PolygonSet merge_tiles(const std::vector<PolygonSet>& tiles) {
  std::vector<CPolygonWithHoles> parts;
  for (const auto& tile : tiles) tile.polygons_with_holes(std::back_inserter(parts));
  PolygonSet merged;
  if (!parts.empty()) merged.join(parts.begin(), parts.end());
  return merged;
}

}  // namespace

std::vector<geometry::PolygonWithHoles> TileUnion::merged() const {
  return to_polygons(merge_tiles(impl_->tiles));
}

std::vector<geometry::PolygonWithHoles> TileUnion::subtract_from(
    const geometry::PolygonWithHoles& region) const {
  PolygonSet rest(geometry::cgal::to_cgal(region));
  rest.difference(merge_tiles(impl_->tiles));
  return to_polygons(rest);
}

}  // namespace fpx::coverage::detail

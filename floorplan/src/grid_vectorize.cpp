#include "fpx/floorplan/grid_vectorize.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>
#include <utility>

#include "fpx/geometry/input_error.hpp"
#include "free_space_simplify.hpp"

namespace fpx::floorplan {

namespace {

// Free mask, one byte per cell, row 0 = grid row 0 (the bottom).
cv::Mat free_mask(const OccupancyGrid& grid, const GridVectorizeConfig& config,
                  std::size_t& free_cells) {
  cv::Mat mask(grid.height, grid.width, CV_8U);
  free_cells = 0;
  for (int y = 0; y < grid.height; ++y) {
    unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = 0; x < grid.width; ++x) {
      const int v = grid.at(x, y);
      const bool free = v < 0 ? config.unknown_is_free : v < config.occupied_min_value;
      row[x] = free ? 1 : 0;
      free_cells += free;
    }
  }
  return mask;
}

// Lattice corners (see vectorize_grid) where two free cells touch only at a corner,
// a 2x2 block [F O; O F]: the boundary passes such a point twice.
std::set<std::pair<int, int>> diagonal_contacts(const cv::Mat& mask) {
  std::set<std::pair<int, int>> corners;
  for (int y = 0; y + 1 < mask.rows; ++y) {
    const unsigned char* r0 = mask.ptr<unsigned char>(y);
    const unsigned char* r1 = mask.ptr<unsigned char>(y + 1);
    for (int x = 0; x + 1 < mask.cols; ++x) {
      const bool a = r0[x], b = r0[x + 1], c = r1[x], d = r1[x + 1];
      if ((a && d && !b && !c) || (b && c && !a && !d)) corners.insert({2 * x + 2, 2 * y + 2});
    }
  }
  return corners;
}

// OpenCV traces 8-connected chains, which cut across the corners where the
// boundary turns. The exact boundary runs along even lattice lines: for each
// diagonal step from p to q, put back the corner with both coordinates even.
// Then keep only the vertices where the direction changes.
std::vector<cv::Point> rectilinear_corners(const std::vector<cv::Point>& chain) {
  std::vector<cv::Point> path;
  path.reserve(chain.size() * 2);
  for (std::size_t i = 0, n = chain.size(); i < n; ++i) {
    const cv::Point p = chain[i], q = chain[(i + 1) % n];
    path.push_back(p);
    if (p.x != q.x && p.y != q.y)
      path.push_back(p.x % 2 == 0 ? cv::Point(p.x, q.y) : cv::Point(q.x, p.y));
  }
  std::vector<cv::Point> corners;
  for (std::size_t i = 0, n = path.size(); i < n; ++i) {
    const cv::Point prev = path[(i + n - 1) % n], p = path[i], next = path[(i + 1) % n];
    const cv::Point d0 = p - prev, d1 = next - p;
    if (d0.x * d1.y - d0.y * d1.x != 0) corners.push_back(p);
  }
  return corners;
}

// Lattice coordinate k is cell corner k / 2 (see the lattice in vectorize_grid). At a
// diagonal contact the vertex is replaced by a chamfer of kContactChamfer cells along
// its two edges, p - e d_in and p + e d_out: the two passes of the boundary then lie
// in different quadrants of the contact and no longer touch, and the area changes by
// e^2 / 2 cells per pass.
constexpr double kContactChamfer = 1e-3;  // [cells]

geometry::Ring to_world_ring(const std::vector<cv::Point>& contour, const OccupancyGrid& grid,
                             const std::set<std::pair<int, int>>& contacts) {
  geometry::Ring ring;
  const std::vector<cv::Point> corners = rectilinear_corners(contour);
  ring.points.reserve(corners.size());
  for (std::size_t i = 0, n = corners.size(); i < n; ++i) {
    const cv::Point p = corners[i];
    if (!contacts.count({p.x, p.y})) {
      ring.points.push_back(grid.corner_to_world(0.5 * p.x, 0.5 * p.y));
      continue;
    }
    const cv::Point prev = corners[(i + n - 1) % n], next = corners[(i + 1) % n];
    const auto unit = [](cv::Point d) {
      return cv::Point2d(d.x > 0 ? 1 : (d.x < 0 ? -1 : 0), d.y > 0 ? 1 : (d.y < 0 ? -1 : 0));
    };
    const cv::Point2d in = unit(p - prev), out = unit(next - p), c(0.5 * p.x, 0.5 * p.y);
    const cv::Point2d a = c - kContactChamfer * in, b = c + kContactChamfer * out;
    ring.points.push_back(grid.corner_to_world(a.x, a.y));
    ring.points.push_back(grid.corner_to_world(b.x, b.y));
  }
  return ring;
}

}  // namespace

GridRegions vectorize_grid(const OccupancyGrid& grid, const GridVectorizeConfig& config,
                           const std::string& grid_file) {
  GridRegions result;
  if (grid.width <= 0 || grid.height <= 0)
    throw geometry::InputError(grid_file, "map is empty (0 cells)");
  cv::Mat mask = free_mask(grid, config, result.free_cells);
  if (result.free_cells == 0)
    throw geometry::InputError(grid_file, "map has no free cell (all occupied or unknown)");
  if (config.min_passage_width_m > 0.0) {
    // Opening = erosion then dilation: keeps exactly the union of all discs
    // of diameter d that fit in the free space.
    const int k =
        std::max(2, static_cast<int>(std::lround(config.min_passage_width_m / grid.resolution_m)));
    // Disc kernel: the cells whose centres lie within k/2 of the k x k
    // window's centre (OpenCV's small ellipses are crosses, which let
    // one-cell passages through).
    cv::Mat disc(k, k, CV_8U);
    for (int r = 0; r < k; ++r)
      for (int q = 0; q < k; ++q) {
        const double dx = q + 0.5 - 0.5 * k, dy = r + 0.5 - 0.5 * k;
        disc.at<std::uint8_t>(r, q) = dx * dx + dy * dy <= 0.25 * k * k ? 1 : 0;
      }
    // Erode with the kernel anchored at (a, a), dilate with the reflected
    // anchor (k-1-a): OpenCV does not reflect the kernel, and an even kernel
    // would otherwise shift the result by a cell. Outside the grid is not free.
    const int a = k / 2;
    cv::Mat eroded, opened;
    cv::erode(mask, eroded, disc, {a, a}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::dilate(eroded, opened, disc, {k - 1 - a, k - 1 - a}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    result.narrow_cells_removed = static_cast<std::size_t>(cv::countNonZero(mask - opened));
    mask = opened;
    if (cv::countNonZero(mask) == 0)
      throw geometry::InputError(grid_file, "no free space is wider than --min-passage-width");
  }
  const std::set<std::pair<int, int>> contacts = diagonal_contacts(mask);
  result.diagonal_contacts = contacts.size();

  // Lattice of cell centres, edges and corners: cell (x, y) is lattice point
  // (2x+1, 2y+1); a free cell claims its 3x3 lattice neighbourhood (centre,
  // 4 edges, 4 corners). Contours traced through lattice points then run
  // along cell edges, at even lattice coordinates = cell corners.
  cv::Mat lattice = cv::Mat::zeros(2 * grid.height + 1, 2 * grid.width + 1, CV_8U);
  for (int y = 0; y < grid.height; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    unsigned char* out = lattice.ptr<unsigned char>(2 * y + 1);
    for (int x = 0; x < grid.width; ++x) out[2 * x + 1] = row[x] ? 255 : 0;
  }
  cv::dilate(lattice, lattice, cv::Mat::ones(3, 3, CV_8U));

  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;  // next, previous, first child, parent
  cv::findContours(lattice, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);

  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole; collected with its parent
    geometry::PolygonWithHoles polygon;
    polygon.outer = to_world_ring(contours[i], grid, contacts);
    for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[h][0])
      polygon.holes.push_back(to_world_ring(contours[std::size_t(h)], grid, contacts));
    geometry::normalize_orientation(polygon);
    if (config.simplify_tolerance_m > 0.0) {
      // Inward only: free space may be given up, an occupied cell never becomes
      // free (routes and coverage must stay out of everything the map marks).
      polygon = detail::simplify_free_inward(polygon, config.simplify_tolerance_m);
    }
    result.regions.push_back(std::move(polygon));
  }
  std::stable_sort(result.regions.begin(), result.regions.end(), [](const auto& a, const auto& b) {
    return geometry::area(a) > geometry::area(b);
  });
  return result;
}

}  // namespace fpx::floorplan

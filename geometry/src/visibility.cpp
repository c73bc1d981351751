#include "fpx/geometry/visibility.hpp"

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_landmarks_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "boundary_index.hpp"
#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {

namespace {

using Traits = CGAL::Arr_segment_traits_2<cgal::Kernel>;
// Face data: true for faces of the free region.
using Arrangement = CGAL::Arrangement_2<Traits, CGAL::Arr_face_extended_dcel<Traits, bool>>;
using OutputArrangement = CGAL::Arrangement_2<Traits>;
using Visibility = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;
using PointLocation = CGAL::Arr_landmarks_point_location<Arrangement>;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void check_sector(const SectorConfig& s) {
  if (!(s.range_m > 0.0)) throw std::invalid_argument("sector range_m must be > 0");
  if (!(s.fov_rad > 0.0)) throw std::invalid_argument("sector fov_rad must be > 0");
  if (!(s.max_chord_error_m > 0.0))
    throw std::invalid_argument("sector max_chord_error_m must be > 0");
  if (!std::isfinite(s.heading_rad))
    throw std::invalid_argument("sector heading_rad must be finite");
}

std::string describe(const Point2& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.6g, %.6g)", p.x(), p.y());
  return text;
}

}  // namespace

Ring sector_polygon(const Point2& center, const SectorConfig& sector) {
  check_sector(sector);
  if (!std::isfinite(sector.range_m))
    throw std::invalid_argument("sector_polygon needs a finite range");
  const double r = sector.range_m;
  const bool full = sector.fov_rad >= kTwoPi;
  const double span = full ? kTwoPi : sector.fov_rad;
  // Sagitta of a chord spanning angle t: r (1 - cos(t / 2)) <= e. Chords are
  // capped at 90 deg so the polygon keeps the shape of the sector.
  const double ratio = std::min(sector.max_chord_error_m / r, 1.0);
  const double max_step = std::min(2.0 * std::acos(1.0 - ratio), std::numbers::pi / 2.0);
  const int min_steps = full ? 4 : 1;
  const int steps = std::max(min_steps, static_cast<int>(std::ceil(span / max_step)));
  Ring ring;
  if (full) {
    for (int k = 0; k < steps; ++k) {
      const double t = sector.heading_rad + span * k / steps;
      ring.points.emplace_back(center.x() + r * std::cos(t), center.y() + r * std::sin(t));
    }
    return ring;
  }
  ring.points.push_back(center);
  const double start = sector.heading_rad - 0.5 * span;
  for (int k = 0; k <= steps; ++k) {
    const double t = start + span * k / steps;
    ring.points.emplace_back(center.x() + r * std::cos(t), center.y() + r * std::sin(t));
  }
  return ring;
}

struct VisibilityComputer::Impl {
  explicit Impl(const PolygonWithHoles& region) : index(region) {
    std::vector<cgal::Segment> segments;
    for (const Segment2& s : boundary_segments(region))
      segments.emplace_back(cgal::to_cgal(s.a), cgal::to_cgal(s.b));
    CGAL::insert(arrangement, segments.begin(), segments.end());
    // Rings are oriented with the free region on their left, and CGAL keeps
    // each curve's source/target through splits, so a bounded face is free
    // exactly when its outer boundary runs along the curves' directions.
    for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f) {
      f->set_data(false);
      if (f->is_unbounded() || f->number_of_outer_ccbs() == 0) continue;
      const auto h = f->outer_ccb();
      f->set_data(h->curve().source() == h->source()->point());
    }
    box = bounding_box(region);
    visibility.attach(arrangement);
    locator.attach(arrangement);
  }

  // The exact visibility polygon of q as a CGAL polygon (CCW).
  cgal::Polygon visibility_polygon(const Point2& viewpoint) const {
    const cgal::Point q = cgal::to_cgal(viewpoint);
    OutputArrangement out;
    OutputArrangement::Face_handle face;
    const auto location = locator.locate(q);
    const std::string where = describe(viewpoint);
    if (const auto* f = boost::get<Arrangement::Face_const_handle>(&location)) {
      if (!(*f)->data())
        throw std::invalid_argument("viewpoint " + where + " is outside the free region");
      face = visibility.compute_visibility(q, *f, out);
    } else if (const auto* e = boost::get<Arrangement::Halfedge_const_handle>(&location)) {
      // On an edge: look into the free face next to it.
      Arrangement::Halfedge_const_handle h = (*e)->face()->data() ? *e : (*e)->twin();
      if (!h->face()->data())
        throw std::invalid_argument("viewpoint " + where + " is on a wall with no free side");
      face = visibility.compute_visibility(q, h, out);
    } else if (const auto* v = boost::get<Arrangement::Vertex_const_handle>(&location)) {
      // On a vertex: CGAL wants a halfedge ending at it whose face is free.
      auto first = (*v)->incident_halfedges();
      auto h = first;
      bool found = false;
      do {
        if (h->face()->data()) {
          found = true;
          break;
        }
      } while (++h != first);
      if (!found)
        throw std::invalid_argument("viewpoint " + where + " is on a corner with no free side");
      face = visibility.compute_visibility(q, Arrangement::Halfedge_const_handle(h), out);
    } else {
      throw std::invalid_argument("viewpoint " + where + " could not be located");
    }
    cgal::Polygon polygon;
    auto first = face->outer_ccb();
    auto h = first;
    do {
      polygon.push_back(h->source()->point());
    } while (++h != first);
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    return polygon;
  }

  Arrangement arrangement;
  Visibility visibility;
  PointLocation locator;
  detail::BoundaryIndex index;
  Eigen::AlignedBox2d box;
};

VisibilityComputer::VisibilityComputer(const PolygonWithHoles& free_region) {
  if (const auto problem = find_polygon_problem(free_region))
    throw std::invalid_argument("VisibilityComputer: invalid free region: " + *problem);
  impl_ = std::make_unique<Impl>(free_region);
}

VisibilityComputer::~VisibilityComputer() = default;
VisibilityComputer::VisibilityComputer(VisibilityComputer&&) noexcept = default;
VisibilityComputer& VisibilityComputer::operator=(VisibilityComputer&&) noexcept = default;

Ring VisibilityComputer::compute(const Point2& viewpoint) const {
  return cgal::to_ring(impl_->visibility_polygon(viewpoint));
}

std::vector<Ring> VisibilityComputer::compute(const Point2& viewpoint,
                                              const SectorConfig& sector) const {
  check_sector(sector);
  const cgal::Polygon visible_region = impl_->visibility_polygon(viewpoint);
  if (!std::isfinite(sector.range_m) && sector.fov_rad >= kTwoPi)
    return {cgal::to_ring(visible_region)};
  SectorConfig cut = sector;
  if (!std::isfinite(cut.range_m)) {
    // Unlimited range: any radius beyond the farthest corner of the plan's box
    // will do. With radius 2D and chords <= 90 deg the polygon contains the
    // disc of radius 2D cos(45 deg) > D.
    double far = 1.0;
    for (const auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::BottomRight,
                              Eigen::AlignedBox2d::TopLeft, Eigen::AlignedBox2d::TopRight})
      far = std::max(far, (impl_->box.corner(corner) - viewpoint).norm());
    cut.range_m = 2.0 * far;
    cut.max_chord_error_m = cut.range_m;
  }
  const cgal::Polygon clip = cgal::to_cgal(sector_polygon(viewpoint, cut));
  std::vector<cgal::PolygonWithHoles> pieces;
  CGAL::intersection(visible_region, clip, std::back_inserter(pieces));
  std::vector<Ring> result;
  result.reserve(pieces.size());
  for (const cgal::PolygonWithHoles& piece : pieces)
    result.push_back(cgal::to_ring(piece.outer_boundary()));
  return result;
}

bool VisibilityComputer::visible(const Point2& a, const Point2& b) const {
  return impl_->index.visible(a, b);
}

bool VisibilityComputer::contains(const Point2& p) const { return impl_->index.contains(p); }

bool VisibilityComputer::visible_from_inside(const Point2& a, const Point2& b) const {
  return impl_->index.segment_clear_from(a, b);
}

}  // namespace fpx::geometry

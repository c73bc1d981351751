#include "fpx/coverage/coverage_exact.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "coverage_raster.hpp"
#include "coverage_tile_union.hpp"
#include "coverage_wall_intervals.hpp"
#include "fpx/geometry/visibility.hpp"

namespace fpx::coverage {

namespace {

// Area centroid of a polygon with holes: sum over rings of the signed
// shoelace moments, c = (1 / 6A) sum (p_i + p_{i+1}) (p_i x p_{i+1}).
geometry::Point2 centroid(const geometry::PolygonWithHoles& polygon) {
  double a2 = 0.0;
  geometry::Point2 moment(0.0, 0.0);
  auto accumulate = [&](const geometry::Ring& ring) {
    const auto& p = ring.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const geometry::Point2& u = p[i];
      const geometry::Point2& v = p[(i + 1) % p.size()];
      const double cross = u.x() * v.y() - v.x() * u.y();
      a2 += cross;
      moment += (u + v) * cross;
    }
  };
  accumulate(polygon.outer);
  for (const auto& h : polygon.holes) accumulate(h);
  if (std::abs(a2) < 1e-300)
    return polygon.outer.points.empty() ? geometry::Point2(0, 0) : polygon.outer.points[0];
  return moment / (3.0 * a2);
}

HeatMap empty_heat_map(const floorplan::Plan& plan, double cell_m) {
  HeatMap heat;
  if (!(cell_m > 0.0)) return heat;
  const detail::GridFrame frame =
      detail::frame_around(geometry::bounding_box(plan.free), cell_m, 1);
  heat.origin = frame.origin;
  heat.cell_m = cell_m;
  heat.cols = frame.cols;
  heat.rows = frame.rows;
  heat.counts.assign(static_cast<std::size_t>(frame.cols) * frame.rows, 0);
  heat.free.assign(heat.counts.size(), 0);
  std::vector<const geometry::Ring*> rings{&plan.free.outer};
  for (const auto& h : plan.free.holes) rings.push_back(&h);
  detail::fill_rings(frame, rings, [&](int row, int c0, int c1) {
    std::fill_n(heat.free.begin() + static_cast<std::ptrdiff_t>(row) * frame.cols + c0, c1 - c0, 1);
  });
  return heat;
}

void add_to_heat_map(HeatMap& heat, const std::vector<geometry::Ring>& pieces) {
  if (heat.counts.empty() || pieces.empty()) return;
  detail::GridFrame frame{heat.origin, heat.cell_m, heat.cols, heat.rows};
  std::vector<const geometry::Ring*> rings;
  for (const auto& p : pieces) rings.push_back(&p);
  detail::fill_rings(frame, rings, [&](int row, int c0, int c1) {
    const std::size_t base = static_cast<std::size_t>(row) * heat.cols;
    for (int c = c0; c < c1; ++c) ++heat.counts[base + c];
  });
}

}  // namespace

std::uint32_t HeatMap::max_count() const {
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

CoverageResult compute_coverage(const floorplan::Plan& plan, const std::vector<PoseSample>& samples,
                                const CoverageConfig& config) {
  check_coverage_sensor(config.sensor);
  if (!(config.tile_m > 0.0)) throw std::invalid_argument("coverage tile size must be > 0");
  const geometry::VisibilityComputer visibility(plan.free);
  detail::WallIntervals walls(geometry::boundary_segments(plan.free));
  detail::TileUnion seen(plan.free, config.tile_m);

  CoverageResult result;
  result.free_area_m2 = geometry::area(plan.free);
  result.wall_length_m = walls.total_length();
  result.heat = empty_heat_map(plan, config.heat_cell_m);
  if (!samples.empty()) {
    result.path_length_m = samples.back().distance_m;
    result.duration_s = samples.back().t_s - samples.front().t_s;
  }
  geometry::SectorConfig sector;
  sector.range_m = config.sensor.range_m;
  sector.fov_rad = config.sensor.fov_rad;
  sector.max_chord_error_m = config.sensor.max_chord_error_m;

  // A pose that repeats the previous one (turning in place with a 360 deg
  // sensor, standing still) sees the same polygon: only the heat map counts it.
  const bool all_around = config.sensor.fov_rad >= 2.0 * M_PI;
  std::optional<PoseSample> previous;
  std::vector<geometry::Ring> pieces;
  result.samples.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PoseSample& s = samples[i];
    CoverageSample out{s.t_s, s.distance_m, 0.0, 0.0, visibility.contains(s.position)};
    if (out.inside) {
      const bool repeat = previous && previous->position == s.position &&
                          (all_around || previous->yaw_rad == s.yaw_rad);
      if (!repeat) {
        sector.heading_rad = s.yaw_rad + config.sensor.mount_yaw_rad;
        pieces = visibility.compute(s.position, sector);
        seen.add(pieces);
        const auto candidates = walls.near(s.position, config.sensor.range_m);
        for (const auto& piece : pieces) walls.add(piece, candidates);
        previous = s;
      }
      add_to_heat_map(result.heat, pieces);
    } else {
      ++result.poses_outside;
    }
    out.area_fraction =
        result.free_area_m2 > 0.0 ? std::min(1.0, seen.area() / result.free_area_m2) : 0.0;
    out.wall_fraction = result.wall_length_m > 0.0
                            ? std::min(1.0, walls.seen_length() / result.wall_length_m)
                            : 0.0;
    result.samples.push_back(out);
    if (config.progress) config.progress(i + 1, samples.size());
  }

  result.seen_area_m2 = seen.area();
  result.area_fraction = result.samples.empty() ? 0.0 : result.samples.back().area_fraction;
  result.seen_wall_length_m = walls.seen_length();
  result.wall_fraction = result.samples.empty() ? 0.0 : result.samples.back().wall_fraction;
  result.seen = seen.merged();
  result.seen_walls = walls.seen_segments();
  result.unseen_walls = walls.unseen_segments();
  for (auto& polygon : seen.subtract_from(plan.free)) {
    const double a = geometry::area(polygon);
    if (a < config.min_unseen_area_m2) continue;
    result.unseen_regions.push_back({polygon, a, centroid(polygon)});
  }
  std::sort(result.unseen_regions.begin(), result.unseen_regions.end(),
            [](const UnseenRegion& a, const UnseenRegion& b) { return a.area_m2 > b.area_m2; });
  return result;
}

}  // namespace fpx::coverage

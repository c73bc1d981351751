#include "as_built_offset.hpp"

#include <Eigen/LU>
#include <cmath>

#include "fpx/floorplan/as_built.hpp"
#include "fpx/geometry/portable_random.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

namespace {

// Below this |sin| of the turn between adjacent edges the offset lines are
// nearly parallel and their intersection runs away (it moves by
// |d_a - d_b| / sin(turn)); the vertex then moves along the mean normal.
constexpr double kParallelSin = 0.2;

geometry::Point2 left_normal(const geometry::Point2& a, const geometry::Point2& b) {
  const geometry::Point2 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) return geometry::Point2::Zero();
  return geometry::Point2(-d.y(), d.x()) / length;
}

// The ring with its offsets scaled by `factor`, or nullopt when it is no
// longer simple or has flipped its orientation.
std::optional<geometry::Ring> try_ring(const geometry::Ring& ring, const std::vector<double>& d,
                                       double factor) {
  std::vector<double> scaled(d);
  for (double& v : scaled) v *= factor;
  geometry::Ring out = as_built_steps::offset_edges(ring, scaled);
  const bool same_turn = (geometry::signed_area(out) > 0.0) == (geometry::signed_area(ring) > 0.0);
  if (!same_turn || !geometry::is_simple(out)) return std::nullopt;
  return out;
}

struct Drawn {
  std::vector<std::vector<double>> offsets;  // per ring: outer, then holes [m]
};

Drawn draw(const geometry::PolygonWithHoles& free, double sigma_m, std::mt19937_64& rng) {
  Drawn drawn;
  const auto ring_draws = [&](const geometry::Ring& ring) {
    std::vector<double> d(ring.points.size());
    for (double& v : d) v = sigma_m * geometry::normal01(rng);
    drawn.offsets.push_back(std::move(d));
  };
  ring_draws(free.outer);
  for (const geometry::Ring& hole : free.holes) ring_draws(hole);
  return drawn;
}

// Every ring offset by `factor` times its draws (each ring falling back on
// its own); counts the rings that fell back.
geometry::PolygonWithHoles apply(const geometry::PolygonWithHoles& free, const Drawn& drawn,
                                 double factor, std::size_t& fallbacks) {
  const auto one = [&](const geometry::Ring& ring, const std::vector<double>& d) {
    for (double f : {factor, 0.5 * factor, 0.25 * factor})
      if (auto r = try_ring(ring, d, f)) {
        fallbacks += f != factor;
        return *r;
      }
    ++fallbacks;
    return ring;
  };
  geometry::PolygonWithHoles out;
  out.outer = one(free.outer, drawn.offsets[0]);
  for (std::size_t h = 0; h < free.holes.size(); ++h)
    out.holes.push_back(one(free.holes[h], drawn.offsets[h + 1]));
  return out;
}

}  // namespace

namespace as_built_steps {

geometry::Ring offset_edges(const geometry::Ring& ring, const std::vector<double>& offsets) {
  const auto& p = ring.points;
  const std::size_t n = p.size();
  geometry::Ring out;
  out.points.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = (j + n - 1) % n;  // the edge ending at p[j]
    const geometry::Point2 a = left_normal(p[i], p[j]), b = left_normal(p[j], p[(j + 1) % n]);
    // The new vertex p[j] + y lies on both offset lines: a.y = d_i, b.y = d_j.
    const double det = a.x() * b.y() - a.y() * b.x();
    geometry::Point2 y;
    if (std::abs(det) < kParallelSin) {
      y = 0.5 * (offsets[i] * a + offsets[j] * b);
    } else {
      Eigen::Matrix2d M;
      M << a.transpose(), b.transpose();
      y = M.inverse() * Eigen::Vector2d(offsets[i], offsets[j]);
    }
    out.points[j] = p[j] + y;
  }
  return out;
}

}  // namespace as_built_steps

std::optional<std::string> offset_walls(geometry::PolygonWithHoles& free, double sigma_m,
                                        std::mt19937_64& rng) {
  if (sigma_m <= 0.0) return std::nullopt;
  const Drawn drawn = draw(free, sigma_m, rng);
  for (double factor : {1.0, 0.5, 0.25}) {
    std::size_t fallbacks = 0;
    geometry::PolygonWithHoles out = apply(free, drawn, factor, fallbacks);
    if (geometry::find_polygon_problem(out)) continue;
    free = std::move(out);
    if (factor == 1.0 && fallbacks == 0) return std::nullopt;
    return "as built: wall offsets reduced to keep the polygon valid (" +
           std::to_string(fallbacks) + " rings" +
           (factor < 1.0 ? ", all rings scaled by " + std::to_string(factor) : std::string()) + ")";
  }
  return "as built: wall offsets dropped (every try crossed rings)";
}

}  // namespace fpx::floorplan

// TSPLIB 95 distance functions (Reinelt, "TSPLIB 95", section 2).

#include <cmath>
#include <memory>

#include "fpx/coverage/tsplib.hpp"

namespace fpx::coverage {

std::int64_t tsplib_nint(double x) { return static_cast<std::int64_t>(x + 0.5); }

std::int64_t tsplib_euc_2d(const geometry::Point2& a, const geometry::Point2& b) {
  return tsplib_nint((a - b).norm());
}

std::int64_t tsplib_ceil_2d(const geometry::Point2& a, const geometry::Point2& b) {
  return static_cast<std::int64_t>(std::ceil((a - b).norm()));
}

std::int64_t tsplib_att(const geometry::Point2& a, const geometry::Point2& b) {
  const double r = std::sqrt((a - b).squaredNorm() / 10.0);
  const std::int64_t t = tsplib_nint(r);
  return static_cast<double>(t) < r ? t + 1 : t;
}

namespace {

// DDD.MM -> radians with TSPLIB's PI. The degrees are the integer part
// (truncation, as in the TSPLIB FAQ and the codes that reproduce its optima),
// the fraction holds minutes: rad = PI (deg + 5 min / 3) / 180.
double geo_radians(double ddd_mm) {
  constexpr double kPi = 3.141592;
  const double deg = std::trunc(ddd_mm);
  const double min = ddd_mm - deg;
  return kPi * (deg + 5.0 * min / 3.0) / 180.0;
}

}  // namespace

std::int64_t tsplib_geo(const geometry::Point2& a, const geometry::Point2& b) {
  constexpr double kRrr = 6378.388;  // TSPLIB's earth radius [km]
  const double lat_a = geo_radians(a.x()), lon_a = geo_radians(a.y());
  const double lat_b = geo_radians(b.x()), lon_b = geo_radians(b.y());
  const double q1 = std::cos(lon_a - lon_b);
  const double q2 = std::cos(lat_a - lat_b);
  const double q3 = std::cos(lat_a + lat_b);
  // d = (int)(RRR acos(((1 + q1) q2 - (1 - q1) q3) / 2) + 1)
  return static_cast<std::int64_t>(kRrr * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) +
                                   1.0);
}

std::int64_t TsplibInstance::distance(std::size_t i, std::size_t j) const {
  if (i == j) return 0;
  switch (weight_type) {
    case TsplibWeightType::kEuc2d:
      return tsplib_euc_2d(coords[i], coords[j]);
    case TsplibWeightType::kCeil2d:
      return tsplib_ceil_2d(coords[i], coords[j]);
    case TsplibWeightType::kAtt:
      return tsplib_att(coords[i], coords[j]);
    case TsplibWeightType::kGeo:
      return tsplib_geo(coords[i], coords[j]);
    case TsplibWeightType::kExplicit:
      return weights[i * dimension + j];
  }
  return 0;
}

TspDistances TsplibInstance::distances() const {
  if (weight_type == TsplibWeightType::kExplicit) return TspDistances::matrix(dimension, weights);
  auto copy = std::make_shared<const TsplibInstance>(*this);
  return TspDistances::function(dimension, [copy](std::size_t i, std::size_t j) {
    return static_cast<double>(copy->distance(i, j));
  });
}

}  // namespace fpx::coverage

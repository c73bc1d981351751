#include "fpx/floorplan/geojson_projection.hpp"

#include <cmath>
#include <numbers>

namespace fpx::floorplan {
namespace {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis [m]
constexpr double kF = 1.0 / 298.257223563;  // WGS84 flattening
constexpr double kE2 = kF * (2.0 - kF);     // first eccentricity squared
constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

LocalTangentPlane LocalTangentPlane::at(double lon0_deg, double lat0_deg) {
  const double phi = lat0_deg * kDeg;
  const double s = std::sin(phi);
  const double w = 1.0 - kE2 * s * s;
  LocalTangentPlane p;
  p.lon0_deg = lon0_deg;
  p.lat0_deg = lat0_deg;
  p.meridian_radius_m = kA * (1.0 - kE2) / (w * std::sqrt(w));
  p.parallel_radius_m = kA / std::sqrt(w) * std::cos(phi);
  return p;
}

geometry::Point2 LocalTangentPlane::project(double lon_deg, double lat_deg) const {
  const double dlon = std::remainder(lon_deg - lon0_deg, 360.0);  // wrap to [-180, 180]
  return {dlon * kDeg * parallel_radius_m, (lat_deg - lat0_deg) * kDeg * meridian_radius_m};
}

geometry::Point2 web_mercator_to_lonlat(double x, double y) {
  return {x / kA / kDeg, (2.0 * std::atan(std::exp(y / kA)) - std::numbers::pi / 2.0) / kDeg};
}

}  // namespace fpx::floorplan

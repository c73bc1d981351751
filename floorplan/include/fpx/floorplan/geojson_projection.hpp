#pragma once
// Longitude/latitude (WGS84) to a local metric frame around an origin: an
// equirectangular projection scaled by the ellipsoid's radii of curvature at
// the origin latitude phi0,
//   x = (lambda - lambda0) N(phi0) cos(phi0),   y = (phi - phi0) M(phi0),
//   M = a (1 - e^2) / (1 - e^2 sin^2 phi0)^(3/2)   (meridian radius),
//   N = a / sqrt(1 - e^2 sin^2 phi0)               (prime-vertical radius),
// with a = 6378137 m, f = 1 / 298.257223563, e^2 = f (2 - f).
//
// Accuracy: scale is exact at the origin. East-west distances at a point d
// metres north or south of the origin are off by a relative d tan(phi0) / R
// (the parallel's radius changes with latitude), north-south ones by about
// (3/2) e^2 sin(2 phi0) d / R (R ~ 6.37e6 m). With the origin at the centre of a
// 100 m building (d <= 50 m) below 60 deg latitude that is < 1.4e-5 (1.4 mm over
// 100 m); at d = 1 km and phi0 = 45 deg it is 1.6e-4.
// x points east, y north; longitudes are wrapped across the antimeridian.

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct LocalTangentPlane {
  double lon0_deg = 0.0;           ///< origin longitude [deg]
  double lat0_deg = 0.0;           ///< origin latitude [deg]
  double meridian_radius_m = 0.0;  ///< M(phi0) [m]
  double parallel_radius_m = 0.0;  ///< N(phi0) cos(phi0) [m]

  /// The plane tangent at (lon0, lat0) on the WGS84 ellipsoid.
  static LocalTangentPlane at(double lon0_deg, double lat0_deg);
  /// (lon, lat) [deg] -> (east, north) [m].
  geometry::Point2 project(double lon_deg, double lat_deg) const;
};

/// Spherical Web Mercator (EPSG:3857) metres -> (lon, lat) [deg], R = 6378137 m:
///   lon = x / R,  lat = 2 atan(exp(y / R)) - pi / 2.
geometry::Point2 web_mercator_to_lonlat(double x, double y);

}  // namespace fpx::floorplan

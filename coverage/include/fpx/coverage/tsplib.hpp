#pragma once
// TSPLIB 95 symmetric TSP instances (.tsp) and tours (.tour).
//
// Supported EDGE_WEIGHT_TYPEs: EUC_2D, CEIL_2D, ATT, GEO and EXPLICIT with
// EDGE_WEIGHT_FORMAT FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW or
// LOWER_DIAG_ROW. Distances are TSPLIB's integers (its own rounding), so tour
// lengths compare directly with published optima. Malformed input throws
// fpx::geometry::InputError(file, what).

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "fpx/coverage/tsp.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage {

enum class TsplibWeightType { kEuc2d, kCeil2d, kAtt, kGeo, kExplicit };

struct TsplibInstance {
  std::string name;
  std::string comment;
  std::size_t dimension = 0;
  TsplibWeightType weight_type = TsplibWeightType::kEuc2d;
  /// Node coordinates as written in the file (GEO: DDD.MM latitude, longitude).
  std::vector<geometry::Point2> coords;
  /// EXPLICIT only: the full symmetric dimension x dimension matrix, row-major.
  std::vector<std::int64_t> weights;

  /// TSPLIB distance between 0-based nodes i and j.
  std::int64_t distance(std::size_t i, std::size_t j) const;
  /// The instance's distances for the solver (shares a copy of the data).
  TspDistances distances() const;
};

/// TSPLIB's rounding to the nearest integer: nint(x) = (int)(x + 0.5).
std::int64_t tsplib_nint(double x);
/// EUC_2D: nint(Euclidean distance).
std::int64_t tsplib_euc_2d(const geometry::Point2& a, const geometry::Point2& b);
/// CEIL_2D: Euclidean distance rounded up.
std::int64_t tsplib_ceil_2d(const geometry::Point2& a, const geometry::Point2& b);
/// ATT pseudo-Euclidean: r = sqrt((dx^2 + dy^2) / 10), t = nint(r), d = t < r ? t + 1 : t.
std::int64_t tsplib_att(const geometry::Point2& a, const geometry::Point2& b);
/// GEO: coordinates are DDD.MM (degrees.minutes; x latitude, y longitude);
/// great-circle distance on the TSPLIB sphere RRR = 6378.388 km, truncated + 1.
std::int64_t tsplib_geo(const geometry::Point2& a, const geometry::Point2& b);

/// Parses a .tsp stream; `source` names it in errors.
TsplibInstance parse_tsplib(std::istream& in, const std::string& source);
/// Reads a .tsp file.
TsplibInstance read_tsplib(const std::string& path);

struct TsplibTour {
  std::string name;
  /// 0-based node order.
  std::vector<std::size_t> order;
};

/// The TSPLIB TOUR text for a 0-based order (written 1-based, ended by -1 and EOF).
std::string format_tsplib_tour(const std::string& name, const std::vector<std::size_t>& order,
                               const std::string& comment = {});
/// Writes a TOUR file atomically.
void write_tsplib_tour(const std::string& path, const std::string& name,
                       const std::vector<std::size_t>& order, const std::string& comment = {});
/// Parses a TOUR stream; checks that the ids are a permutation of 1..DIMENSION.
TsplibTour parse_tsplib_tour(std::istream& in, const std::string& source);
/// Reads a TOUR file.
TsplibTour read_tsplib_tour(const std::string& path);

}  // namespace fpx::coverage

// TSPLIB .tsp reader and .tour reader / writer.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fpx/coverage/tsplib.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::coverage {

namespace {

using geometry::InputError;

constexpr std::size_t kMaxDimension = 10'000'000;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// Line-oriented cursor over a TSPLIB file; errors name the file and line.
class Reader {
 public:
  Reader(std::istream& in, std::string source) : source_(std::move(source)) {
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
    if (in.bad()) fail("read error");
  }
  bool done() const { return next_ >= lines_.size(); }
  const std::string& line() { return lines_[next_++]; }
  std::size_t line_number() const { return next_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, next_ > 0 ? "line " + std::to_string(next_) + ": " + what : what);
  }

  double number(const std::string& token, const char* what) const {
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0') fail(std::string("non-numeric ") + what + " '" + token + "'");
    if (!std::isfinite(v) || errno == ERANGE)
      fail(std::string("non-finite ") + what + " '" + token + "'");
    return v;
  }

  // Within +-1e11, so that every integer distance (and a tour of up to 10^7 of
  // them) fits in 64 bits.
  double coordinate(const std::string& token) const {
    const double v = number(token, "coordinate");
    if (std::abs(v) > 1e11) fail("coordinate '" + token + "' beyond +-1e11");
    return v;
  }

  std::int64_t integer(const std::string& token, const char* what) const {
    const double v = number(token, what);
    if (v != std::floor(v) || std::abs(v) > 9e15)
      fail(std::string("non-integer ") + what + " '" + token + "'");
    return static_cast<std::int64_t>(v);
  }

  /// Next `count` whitespace-separated numbers, over as many lines as needed.
  std::vector<std::string> tokens(std::size_t count, const char* section) {
    std::vector<std::string> out;
    out.reserve(count);
    while (out.size() < count) {
      if (done())
        fail(std::string(section) + " ends early: expected " + std::to_string(count) +
             " numbers, got " + std::to_string(out.size()));
      const std::string& l = line();
      for (auto& t : split_ws(l)) {
        if (upper(t) == "EOF" || t.find("_SECTION") != std::string::npos)
          fail(std::string(section) + " ends early: expected " + std::to_string(count) +
               " numbers, got " + std::to_string(out.size()));
        out.push_back(std::move(t));
      }
    }
    if (out.size() > count) fail(std::string(section) + " has more numbers than expected");
    return out;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

/// Splits "KEY : VALUE" (colon optional for section keywords).
std::pair<std::string, std::string> key_value(const std::string& line) {
  const auto colon = line.find(':');
  if (colon == std::string::npos) {
    const auto parts = split_ws(line);
    return {upper(parts.empty() ? std::string() : parts.front()), {}};
  }
  return {upper(trim(line.substr(0, colon))), trim(line.substr(colon + 1))};
}

std::size_t parse_dimension(Reader& r, const std::string& value) {
  const auto parts = split_ws(value);
  if (parts.size() != 1) r.fail("bad DIMENSION '" + value + "'");
  const std::int64_t d = r.integer(parts[0], "DIMENSION");
  if (d < 1 || static_cast<std::size_t>(d) > kMaxDimension)
    r.fail("bad DIMENSION " + std::to_string(d) + " (must be 1.." + std::to_string(kMaxDimension) +
           ")");
  return static_cast<std::size_t>(d);
}

void read_coordinates(Reader& r, TsplibInstance& inst) {
  const std::size_t n = inst.dimension;
  inst.coords.assign(n, geometry::Point2::Zero());
  std::vector<char> seen(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (r.done())
      r.fail("NODE_COORD_SECTION ends early: " + std::to_string(k) + " of " + std::to_string(n) +
             " nodes");
    const auto parts = split_ws(r.line());
    if (parts.size() != 3)
      r.fail("NODE_COORD_SECTION expects 'id x y', got " + std::to_string(parts.size()) +
             " fields");
    const std::int64_t id = r.integer(parts[0], "node id");
    if (id < 1 || static_cast<std::size_t>(id) > n)
      r.fail("node id " + std::to_string(id) + " outside 1.." + std::to_string(n));
    if (seen[id - 1]) r.fail("node id " + std::to_string(id) + " repeated");
    seen[id - 1] = 1;
    inst.coords[id - 1] = {r.coordinate(parts[1]), r.coordinate(parts[2])};
  }
}

void read_weights(Reader& r, TsplibInstance& inst, const std::string& format) {
  const std::size_t n = inst.dimension;
  // (row, column) cells in file order for each format.
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  if (format == "FULL_MATRIX") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) cells.emplace_back(i, j);
  } else if (format == "UPPER_ROW") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) cells.emplace_back(i, j);
  } else if (format == "LOWER_ROW") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j) cells.emplace_back(i, j);
  } else if (format == "UPPER_DIAG_ROW") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j) cells.emplace_back(i, j);
  } else if (format == "LOWER_DIAG_ROW") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j <= i; ++j) cells.emplace_back(i, j);
  } else {
    r.fail("unsupported EDGE_WEIGHT_FORMAT '" + format + "'");
  }
  const auto tokens = r.tokens(cells.size(), "EDGE_WEIGHT_SECTION");
  inst.weights.assign(n * n, 0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::int64_t w = r.integer(tokens[k], "edge weight");
    if (w < 0) r.fail("negative edge weight " + std::to_string(w));
    const auto [i, j] = cells[k];
    if (i == j) continue;
    if (format == "FULL_MATRIX" && j < i && inst.weights[j * n + i] != w)
      r.fail("FULL_MATRIX is not symmetric at (" + std::to_string(i + 1) + ", " +
             std::to_string(j + 1) + ")");
    inst.weights[i * n + j] = w;
    inst.weights[j * n + i] = w;
  }
}

TsplibWeightType parse_weight_type(Reader& r, const std::string& value) {
  const std::string v = upper(value);
  if (v == "EUC_2D") return TsplibWeightType::kEuc2d;
  if (v == "CEIL_2D") return TsplibWeightType::kCeil2d;
  if (v == "ATT") return TsplibWeightType::kAtt;
  if (v == "GEO") return TsplibWeightType::kGeo;
  if (v == "EXPLICIT") return TsplibWeightType::kExplicit;
  r.fail("unsupported EDGE_WEIGHT_TYPE '" + value + "'");
}

}  // namespace

TsplibInstance parse_tsplib(std::istream& in, const std::string& source) {
  Reader r(in, source);
  TsplibInstance inst;
  bool have_type = false, have_weight_type = false, have_coords = false, have_weights = false;
  std::string format;
  while (!r.done()) {
    const std::string raw = trim(r.line());
    if (raw.empty()) continue;
    const auto [key, value] = key_value(raw);
    if (key == "EOF") break;
    if (key == "NAME") {
      inst.name = value;
    } else if (key == "COMMENT") {
      inst.comment = inst.comment.empty() ? value : inst.comment + "\n" + value;
    } else if (key == "TYPE") {
      if (upper(value) != "TSP") r.fail("TYPE '" + value + "' is not a symmetric TSP");
      have_type = true;
    } else if (key == "DIMENSION") {
      if (inst.dimension != 0) r.fail("DIMENSION given twice");
      inst.dimension = parse_dimension(r, value);
    } else if (key == "EDGE_WEIGHT_TYPE") {
      inst.weight_type = parse_weight_type(r, value);
      have_weight_type = true;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      format = upper(value);
    } else if (key == "NODE_COORD_TYPE" || key == "DISPLAY_DATA_TYPE" || key == "CAPACITY") {
      // Informational only.
    } else if (key == "NODE_COORD_SECTION") {
      if (inst.dimension == 0) r.fail("NODE_COORD_SECTION before DIMENSION");
      read_coordinates(r, inst);
      have_coords = true;
    } else if (key == "EDGE_WEIGHT_SECTION") {
      if (inst.dimension == 0) r.fail("EDGE_WEIGHT_SECTION before DIMENSION");
      if (format.empty()) r.fail("EDGE_WEIGHT_SECTION without EDGE_WEIGHT_FORMAT");
      read_weights(r, inst, format);
      have_weights = true;
    } else if (key == "DISPLAY_DATA_SECTION") {
      if (inst.dimension == 0) r.fail("DISPLAY_DATA_SECTION before DIMENSION");
      for (std::size_t k = 0; k < inst.dimension && !r.done(); ++k) r.line();  // not needed
    } else if (key.find("_SECTION") != std::string::npos) {
      r.fail("unsupported section " + key);
    } else if (raw.find(':') == std::string::npos) {
      r.fail("unexpected line '" + raw + "'");
    }
  }
  if (inst.dimension == 0) throw InputError(source, "missing DIMENSION");
  if (!have_weight_type) throw InputError(source, "missing EDGE_WEIGHT_TYPE");
  (void)have_type;  // TYPE is optional in practice; when present it must be TSP.
  if (inst.weight_type == TsplibWeightType::kExplicit) {
    if (!have_weights) throw InputError(source, "missing EDGE_WEIGHT_SECTION");
  } else if (!have_coords) {
    throw InputError(source, "missing NODE_COORD_SECTION");
  }
  return inst;
}

TsplibInstance read_tsplib(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open");
  return parse_tsplib(in, path);
}

std::string format_tsplib_tour(const std::string& name, const std::vector<std::size_t>& order,
                               const std::string& comment) {
  std::ostringstream out;
  out << "NAME : " << name << "\n";
  if (!comment.empty()) out << "COMMENT : " << comment << "\n";
  out << "TYPE : TOUR\n";
  out << "DIMENSION : " << order.size() << "\n";
  out << "TOUR_SECTION\n";
  for (std::size_t v : order) out << (v + 1) << "\n";
  out << "-1\nEOF\n";
  return out.str();
}

void write_tsplib_tour(const std::string& path, const std::string& name,
                       const std::vector<std::size_t>& order, const std::string& comment) {
  geometry::write_file_atomically(path, format_tsplib_tour(name, order, comment));
}

TsplibTour parse_tsplib_tour(std::istream& in, const std::string& source) {
  Reader r(in, source);
  TsplibTour tour;
  std::size_t dimension = 0;
  bool have_section = false;
  while (!r.done()) {
    const std::string raw = trim(r.line());
    if (raw.empty()) continue;
    const auto [key, value] = key_value(raw);
    if (key == "EOF") break;
    if (key == "NAME") {
      tour.name = value;
    } else if (key == "TYPE") {
      if (upper(value) != "TOUR") r.fail("TYPE '" + value + "' is not TOUR");
    } else if (key == "DIMENSION") {
      dimension = parse_dimension(r, value);
    } else if (key == "TOUR_SECTION") {
      have_section = true;
      bool ended = false;
      while (!ended) {
        if (r.done()) r.fail("TOUR_SECTION not ended by -1");
        for (const auto& t : split_ws(r.line())) {
          if (ended) r.fail("numbers after -1 in TOUR_SECTION");
          const std::int64_t id = r.integer(t, "node id");
          if (id == -1) {
            ended = true;
          } else if (id < 1) {
            r.fail("bad node id " + std::to_string(id));
          } else {
            tour.order.push_back(static_cast<std::size_t>(id - 1));
          }
        }
      }
    } else if (raw.find(':') == std::string::npos) {
      r.fail("unexpected line '" + raw + "'");
    }
  }
  if (!have_section) throw InputError(source, "missing TOUR_SECTION");
  const std::size_t n = dimension ? dimension : tour.order.size();
  if (!is_permutation_of_nodes(tour.order, n))
    throw InputError(source, "TOUR_SECTION is not a permutation of 1.." + std::to_string(n));
  return tour;
}

TsplibTour read_tsplib_tour(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open");
  return parse_tsplib_tour(in, path);
}

}  // namespace fpx::coverage

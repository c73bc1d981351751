// DXF reader: entities (and expanded blocks) -> walls and solids in metres,
// on the layers that hold walls.

#include "fpx/floorplan/dxf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dxf_emitter.hpp"
#include "dxf_fill.hpp"
#include "dxf_layers.hpp"
#include "dxf_model.hpp"
#include "dxf_tokens.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

double unit_name_to_metres(const std::string& name) {
  static const std::map<std::string, double> kNames{
      {"m", 1.0},       {"metre", 1.0},   {"meter", 1.0},     {"metres", 1.0}, {"meters", 1.0},
      {"cm", 1e-2},     {"mm", 1e-3},     {"dm", 1e-1},       {"km", 1e3},     {"um", 1e-6},
      {"in", 0.0254},   {"inch", 0.0254}, {"inches", 0.0254}, {"ft", 0.3048},  {"foot", 0.3048},
      {"feet", 0.3048}, {"yd", 0.9144}};
  const auto it = kNames.find(name);
  if (it == kNames.end())
    throw std::runtime_error("config: unknown units '" + name +
                             "' (expected m, cm, mm, dm, km, um, in, ft or yd)");
  return it->second;
}

// Metres per drawing unit and the note explaining where it came from.
std::pair<double, std::string> resolve_units(const DxfConfig& config, std::optional<int> insunits) {
  const std::string header = insunits ? "$INSUNITS=" + std::to_string(*insunits) + " (" +
                                            dxf_insunits_name(*insunits) + ")"
                                      : "no $INSUNITS";
  if (!(config.unit_scale >= 0.0) || !std::isfinite(config.unit_scale))
    throw std::runtime_error("config: unit_scale must be a finite number >= 0");
  if (config.unit_scale > 0.0)
    return {config.unit_scale, "unit_scale override: " + format_number(config.unit_scale) +
                                   " m per drawing unit (header: " + header + ")"};
  if (!config.units.empty()) {
    const double s = unit_name_to_metres(config.units);
    return {s, "units override '" + config.units + "': " + format_number(s) +
                   " m per drawing unit (header: " + header + ")"};
  }
  if (insunits && *insunits != 0) {
    double s = 0.0;
    try {
      s = dxf_insunits_to_metres(*insunits);
    } catch (const std::out_of_range&) {
      throw std::runtime_error("header $INSUNITS=" + std::to_string(*insunits) +
                               " is not a defined unit code; set units in the config");
    }
    return {s, header + ": " + format_number(s) + " m per drawing unit"};
  }
  if (!(config.unitless_scale > 0.0) || !std::isfinite(config.unitless_scale))
    throw std::runtime_error("config: unitless_scale must be a finite number > 0");
  return {config.unitless_scale, header + " (unitless): assuming " +
                                     format_number(config.unitless_scale) + " m per drawing unit"};
}

// True when the text starts like an ASCII DXF: (0, SECTION) after optional comments.
bool looks_like_dxf(std::string_view text) {
  std::istringstream in{std::string(text.substr(0, 4096))};
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) {
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r\xEF\xBB\xBF"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    code = trim(code);
    if (code == "999") continue;
    return code == "0" && trim(value) == "SECTION";
  }
  return false;
}

// "ignored: 1204 TEXT, 88 DIMENSION" (most frequent first).
std::string ignored_note(const std::map<std::string, long>& ignored) {
  std::vector<std::pair<std::string, long>> types(ignored.begin(), ignored.end());
  std::stable_sort(types.begin(), types.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string s;
  for (const auto& [type, count] : types)
    s += (s.empty() ? "ignored: " : ", ") + std::to_string(count) + " " + type;
  return s;
}

std::string names(const std::map<std::string, long>& counts) {
  std::string s;
  for (const auto& [name, count] : counts)
    s += (s.empty() ? "" : ", ") + name + (count > 1 ? " (" + std::to_string(count) + ")" : "");
  return s;
}

void count_note(std::vector<std::string>& notes, long count, const std::string& what) {
  if (count > 0) notes.push_back(std::to_string(count) + " " + what);
}

std::vector<std::string> collection_notes(const dxf::Collected& c, const DxfConfig& config) {
  std::vector<std::string> notes;
  if (!c.ignored.empty()) notes.push_back(ignored_note(c.ignored));
  if (!c.undefined_blocks.empty()) {
    long n = 0;
    for (const auto& [name, count] : c.undefined_blocks) n += count;
    notes.push_back("ignored: " + std::to_string(n) +
                    " INSERT of undefined blocks: " + names(c.undefined_blocks));
  }
  for (const std::string& name : c.external_blocks)
    notes.push_back("external reference block '" + name + "' not loaded");
  count_note(notes, c.paper_space, "paper-space entities skipped");
  count_note(notes, c.degenerate, "degenerate curves skipped (zero length or radius)");
  count_note(notes, c.off_plane, "curves skipped whose plane is perpendicular to the floor");
  std::ostringstream far;
  far << "curves skipped with a point farther than " << config.max_coordinate_m
      << " m from the origin or not finite";
  count_note(notes, c.far_away, far.str());
  count_note(notes, c.bad_hatches, "HATCH entities skipped: malformed boundary data");
  count_note(notes, c.hatch_gaps, "HATCH boundary loops closed across a gap between edges");
  count_note(notes, c.bad_splines, "SPLINE entities skipped: invalid knots, weights or counts");
  if (c.extra_starts > 0)
    notes.push_back("more than one POINT on layer " + config.start_layer +
                    "; the first is the start");
  return notes;
}

// Filled areas on the kept layers: their loops are walls (a hatched wall with no
// outline still separates rooms); when the layers were chosen as walls their
// even-odd fill is also solid.
void add_fills(const dxf::Collected& c, const dxf::LayerChoice& choice, VectorInput& out) {
  long not_simple = 0, dropped = 0;
  for (const dxf::FilledArea& area : c.fills) {
    if (!choice.keeps(area.layer)) continue;
    for (const geometry::Ring& loop : area.loops)
      out.walls.push_back({loop.points, true, area.layer});
    if (!choice.fills_are_solids) continue;
    dxf::Fill fill = dxf::even_odd_fill(area.loops);
    not_simple += fill.loops_not_simple;
    dropped += fill.dropped ? 1 : 0;
    for (auto& p : fill.polygons) out.solids.push_back(std::move(p));
  }
  count_note(out.warnings, not_simple,
             "HATCH/SOLID boundary loops self-intersecting: outlines only, not solid");
  count_note(out.warnings, dropped,
             "HATCH/SOLID fills not representable in doubles: outlines only");
}

std::string no_walls_message(const dxf::Collected& c, const DxfConfig& config) {
  std::string filter;
  for (const std::string& l : config.layers) filter += (filter.empty() ? "" : ", ") + l;
  std::string found;
  for (const auto& [key, use] : c.layers)
    if (use.geometry)
      found += (found.empty() ? "" : ", ") + use.name + " (" + std::to_string(use.entities) + ")";
  return "no walls: no LINE/LWPOLYLINE/POLYLINE/ARC/CIRCLE/ELLIPSE/SPLINE/HATCH " +
         (filter.empty() ? std::string("on the wall layers") : "on layers [" + filter + "]") +
         "; layers with such entities: " + (found.empty() ? std::string("none") : found);
}

VectorInput vector_input(const dxf::Drawing& drawing, const DxfConfig& config,
                         double metres_per_unit) {
  const dxf::Collected c = dxf::collect(drawing, config, metres_per_unit);
  const dxf::LayerChoice choice = dxf::choose_layers(c.layers, config);
  VectorInput out;
  out.start = c.start;
  out.warnings = drawing.warnings;
  out.warnings.push_back(choice.note);
  for (const Polyline& curve : c.curves)
    if (choice.keeps(curve.layer)) out.walls.push_back(curve);
  add_fills(c, choice, out);
  for (std::string& note : collection_notes(c, config)) out.warnings.push_back(std::move(note));
  if (out.walls.empty()) throw std::runtime_error(no_walls_message(c, config));
  return out;
}

}  // namespace

VectorInput parse_dxf(std::string_view text, const std::string& source, const DxfConfig& config) {
  if (text.substr(0, 18) == "AutoCAD Binary DXF")
    throw geometry::InputError(source,
                               "binary DXF is not supported; save the drawing as ASCII DXF");
  if (!looks_like_dxf(text))
    throw geometry::InputError(source,
                               "not a DXF file: expected group-code/value lines starting with "
                               "0 / SECTION");
  try {
    if (!(config.chord_tolerance_m > 0.0) || !std::isfinite(config.chord_tolerance_m))
      throw std::runtime_error("config: chord_tolerance_m must be > 0");
    if (!(config.max_coordinate_m > 0.0))
      throw std::runtime_error("config: max_coordinate_m must be > 0");
    const dxf::Drawing drawing = dxf::build_drawing(dxf::tokenize(text));
    const auto [metres_per_unit, note] = resolve_units(config, drawing.insunits);
    VectorInput out = vector_input(drawing, config, metres_per_unit);
    out.units_note = note;
    return out;
  } catch (const geometry::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw geometry::InputError(source, e.what());
  }
}

VectorInput read_dxf(const std::string& path, const DxfConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError(path, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw geometry::InputError(path, "read error");
  return parse_dxf(buffer.str(), path, config);
}

}  // namespace fpx::floorplan

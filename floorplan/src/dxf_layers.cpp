#include "dxf_layers.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "dxf_model.hpp"

namespace fpx::floorplan::dxf {

namespace {

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == separator) {
      fields.push_back(s.substr(begin, i - begin));
      begin = i + 1;
    }
  }
  return fields;
}

bool letters(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
}

bool letters_or_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  });
}

bool has_any(const std::string& s, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const char* w) { return s.find(w) != std::string::npos; });
}

LayerClass major_class(char discipline, const std::string& major) {
  const bool architecture = discipline == 'A' || discipline == 'I';
  const bool structure = discipline == 'S';
  if (major == "WALL" && (architecture || structure)) return LayerClass::kWall;
  if (major == "GLAZ" && architecture) return LayerClass::kGlazing;
  if ((major == "COLS" || major == "COLM") && (discipline == 'A' || structure))
    return LayerClass::kColumn;
  if (major == "DOOR") return LayerClass::kDoor;
  if (major == "FURN") return LayerClass::kFurniture;
  if (major == "ANNO") return LayerClass::kAnnotation;
  return LayerClass::kOther;
}

bool is_wall_like(LayerClass c) {
  return c == LayerClass::kWall || c == LayerClass::kGlazing || c == LayerClass::kColumn;
}

// "NAME (count), ..." of at most `limit` layers, then "and N more".
std::string list(const std::vector<const LayerUse*>& layers, bool counts, std::size_t limit = 12) {
  std::string s;
  for (std::size_t i = 0; i < layers.size() && i < limit; ++i) {
    s += (i ? ", " : "") + layers[i]->name;
    if (counts) s += " (" + std::to_string(layers[i]->entities) + ")";
  }
  if (layers.size() > limit) s += ", and " + std::to_string(layers.size() - limit) + " more";
  return s;
}

LayerChoice keep(const std::map<std::string, LayerUse>& layers, std::set<std::string> kept,
                 const std::string& why) {
  LayerChoice choice;
  choice.kept = std::move(kept);
  choice.fills_are_solids = true;
  std::vector<const LayerUse*> in, out;
  for (const auto& [key, use] : layers) (choice.kept.count(key) ? in : out).push_back(&use);
  choice.note = why + ": " + (in.empty() ? std::string("none found") : list(in, false));
  if (!out.empty()) choice.note += " (ignored: " + list(out, true) + ")";
  return choice;
}

}  // namespace

std::optional<LayerClass> ncs_class(std::string_view name) {
  const std::vector<std::string> fields = split(upper(name), '-');
  if (fields.size() < 2) return std::nullopt;
  const std::string& discipline = fields[0];
  if (discipline.size() > 2 || !letters(discipline)) return std::nullopt;
  if (fields[1].size() != 4 || !letters_or_digits(fields[1])) return std::nullopt;
  for (std::size_t i = 2; i < fields.size(); ++i)
    if (fields[i].size() > 8 || !letters_or_digits(fields[i])) return std::nullopt;
  if (discipline.size() == 2 && discipline[1] == 'D') return LayerClass::kOther;  // demolition
  for (std::size_t i = 2; i < fields.size(); ++i) {
    const std::string& minor = fields[i];
    if (minor == "DEMO") return LayerClass::kOther;
    if (minor == "IDEN" || minor == "TEXT" || minor == "DIMS" || minor == "NOTE" ||
        minor == "ANNO" || minor == "SYMB" || minor == "NPLT")
      return LayerClass::kAnnotation;
  }
  return major_class(discipline[0], fields[1]);
}

bool wall_like_by_name(std::string_view name) {
  const std::string s = upper(name);
  const bool wall = has_any(
      s, {"WALL", "WAND", "WAENDE", "MAUER", "MUR", "PARED", "GLAS", "GLAZ", "WINDOW", "FENSTER",
          "FENETRE", "COLUMN", "STUETZE", "STUTZE", "PILLAR", "PFEILER", "POTEAU", "PILIER"});
  const bool not_wall = has_any(
      s, {"TEXT",     "TXT",       "DIM",    "BEMASS", "ANNO",    "NOTE",  "FURN",   "MOEBEL",
          "MOBEL",    "DOOR",      "TUER",   "PORTE",  "PUERTA",  "SYMB",  "TAG",    "IDEN",
          "GRID",     "AXIS",      "ACHS",   "DEMO",   "ABBRUCH", "TITLE", "BORDER", "VPORT",
          "VIEWPORT", "DEFPOINTS", "LEGEND", "ROOM",   "RAUM"});
  return wall && !not_wall;
}

bool LayerChoice::keeps(const std::string& layer) const {
  return keep_all || kept.count(upper(layer)) > 0;
}

LayerChoice choose_layers(const std::map<std::string, LayerUse>& layers, const DxfConfig& config) {
  if (!config.layers.empty()) {
    std::set<std::string> kept;
    for (const std::string& l : config.layers) kept.insert(upper(l));
    return keep(layers, kept, "wall layers as given");
  }
  LayerChoice all;
  all.keep_all = true;
  if (config.layer_policy == DxfLayerPolicy::kAll) {
    all.note = "wall layers: every layer (layer policy 'all')";
    return all;
  }
  std::set<std::string> standard, named;
  for (const auto& [key, use] : layers) {
    if (!use.geometry) continue;
    const auto c = ncs_class(use.name);
    if (c && is_wall_like(*c)) standard.insert(key);
    if (!c && wall_like_by_name(use.name)) named.insert(key);
  }
  if (!standard.empty()) return keep(layers, standard, "wall layers by AIA/NCS");
  if (!named.empty()) return keep(layers, named, "wall layers by name");
  all.note =
      "wall layers: no layer named as walls (AIA/NCS or by name), so every layer is kept and "
      "hatches are not solids";
  return all;
}

}  // namespace fpx::floorplan::dxf

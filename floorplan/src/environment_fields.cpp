#include "environment_fields.hpp"

#include <cmath>

#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw geometry::InputError(
        path, "malformed YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

using geometry::InputError;

void Fields::only(const YAML::Node& node, const std::set<std::string>& valid,
                  const std::string& where) const {
  if (!node.IsMap()) throw InputError(file, where + "expected a mapping of keys");
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) throw InputError(file, where + "a key is not a plain name");
    const std::string key = kv.first.as<std::string>();
    if (!valid.count(key)) {
      std::string list;
      for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
      throw InputError(file, where + "unknown key '" + key + "' (valid: " + list + ")");
    }
  }
}

double Fields::number(const YAML::Node& node, const std::string& key) const {
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, "'" + key + "' is not a number");
  }
  if (!std::isfinite(v)) throw InputError(file, "'" + key + "' is not finite");
  return v;
}

Eigen::Vector2d Fields::xy(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 2)
    throw InputError(file, "'" + key + "' must be [x, y]");
  return {number(node[0], key), number(node[1], key)};
}

Eigen::Vector3d Fields::xyz(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 3)
    throw InputError(file, "'" + key + "' must be [x, y, z]");
  return {number(node[0], key), number(node[1], key), number(node[2], key)};
}

geometry::TextureClass Fields::texture(const YAML::Node& node, const std::string& key) const {
  const std::string name = node.as<std::string>("");
  if (name == "textured") return geometry::TextureClass::kTextured;
  if (name == "sparse") return geometry::TextureClass::kSparse;
  if (name == "untextured") return geometry::TextureClass::kUntextured;
  throw InputError(file,
                   "'" + key + "' must be textured, sparse or untextured, not '" + name + "'");
}

Eigen::AlignedBox2d Fields::box(const YAML::Node& node, const std::string& key) const {
  const Eigen::Vector2d lo = xy(node["min"], key + ".min"), hi = xy(node["max"], key + ".max");
  if ((hi.array() <= lo.array()).any())
    throw InputError(file, "'" + key + "': max must exceed min");
  return {lo, hi};
}

}  // namespace fpx::floorplan

#include "preset_fields.hpp"

#include <cmath>

#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {

using geometry::InputError;

void PresetFields::number(const std::string& key, double& out, double scale) {
  fields_[key] = [path = path_, &out, key, scale](const YAML::Node& n) {
    try {
      out = n.as<double>() * scale;
    } catch (const YAML::Exception&) {
      throw InputError(path, "'" + key + "' is not a number");
    }
    if (!std::isfinite(out)) throw InputError(path, "'" + key + "' is not finite");
  };
}

void PresetFields::boolean(const std::string& key, bool& out) {
  fields_[key] = [path = path_, &out, key](const YAML::Node& n) {
    if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false"))
      throw InputError(path, "'" + key + "' must be true or false");
    out = n.Scalar() == "true";
  };
}

void PresetFields::integer(const std::string& key, int& out) {
  fields_[key] = [path = path_, &out, key](const YAML::Node& n) {
    try {
      out = n.as<int>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "'" + key + "' is not an integer");
    }
  };
}

void PresetFields::apply(const YAML::Node& doc,
                         const std::function<void(const std::string&)>& reject) const {
  for (const auto& kv : doc) {
    if (!kv.first.IsScalar()) throw InputError(path_, "a key is not a plain name");
    const std::string key = kv.first.as<std::string>();
    if (reject) reject(key);
    const auto it = fields_.find(key);
    if (it == fields_.end()) {
      std::string list;
      for (const auto& [name, parse] : fields_) list += (list.empty() ? "" : ", ") + name;
      throw InputError(path_, "unknown key '" + key + "' (valid: " + list + ")");
    }
    try {
      it->second(kv.second);
    } catch (const YAML::Exception&) {
      throw InputError(path_, "'" + key + "' has the wrong type");
    }
  }
}

}  // namespace fpx::explorer

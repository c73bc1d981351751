#pragma once
// The key table of a planner preset (planner_preset.cpp, fuel_preset.cpp):
// every key with its parser; a document is applied key by key, and an unknown
// key is an InputError that lists the valid ones.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {

/// The enum `value` names in `names`; else an InputError of `file` that
/// lists the valid names.
template <typename Enum>
Enum parse_enum(const std::string& file, const std::string& key, const std::string& value,
                const std::map<std::string, Enum>& names) {
  const auto it = names.find(value);
  if (it != names.end()) return it->second;
  std::string list;
  for (const auto& [name, e] : names) list += (list.empty() ? "" : ", ") + name;
  throw geometry::InputError(file,
                             "'" + key + "': unknown value '" + value + "' (valid: " + list + ")");
}

class PresetFields {
 public:
  using Parser = std::function<void(const YAML::Node&)>;

  explicit PresetFields(std::string path) : path_(std::move(path)) {}

  /// A finite number, stored times `scale` (degrees to radians).
  void number(const std::string& key, double& out, double scale = 1.0);
  void integer(const std::string& key, int& out);
  void boolean(const std::string& key, bool& out);  ///< true or false
  void custom(const std::string& key, Parser parse) { fields_[key] = std::move(parse); }

  /// Parses every key of `doc`; `reject(key)` may throw for a key this kind
  /// of preset must not have before the unknown-key check.
  void apply(const YAML::Node& doc,
             const std::function<void(const std::string&)>& reject = {}) const;

 private:
  std::string path_;
  std::map<std::string, Parser> fields_;
};

}  // namespace fpx::explorer

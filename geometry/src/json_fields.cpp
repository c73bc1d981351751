#include "fpx/geometry/json_fields.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "fpx/geometry/input_error.hpp"

namespace fpx::geometry {

using nlohmann::json;

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json parse_json_object(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(file, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file, "not a JSON object");
  return j;
}

const json& json_member(const json& j, const std::string& key, const std::string& file,
                        const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(file, "missing key '" + where + key + "'");
  return j.at(key);
}

double json_number(const json& j, const std::string& key, const std::string& file,
                   const std::string& where) {
  const json& v = json_member(j, key, file, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(file, "'" + where + key + "' must be a finite number");
  return v.get<double>();
}

std::size_t json_count(const json& j, const std::string& key, const std::string& file,
                       const std::string& where) {
  const json& v = json_member(j, key, file, where);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    throw InputError(file, "'" + where + key + "' must be a non-negative integer");
  return v.get<std::size_t>();
}

std::string json_text(const json& j, const std::string& key, const std::string& file,
                      const std::string& where) {
  const json& v = json_member(j, key, file, where);
  if (!v.is_string()) throw InputError(file, "'" + where + key + "' must be a string");
  return v.get<std::string>();
}

bool json_bool(const json& j, const std::string& key, const std::string& file,
               const std::string& where) {
  const json& v = json_member(j, key, file, where);
  if (!v.is_boolean()) throw InputError(file, "'" + where + key + "' must be true or false");
  return v.get<bool>();
}

}  // namespace fpx::geometry

#pragma once
// Checked reads of the JSON files fpx writes and reads back (run summaries,
// evaluation results): every failure is an InputError naming the file and the
// key, e.g. "summary.json: 'localization.samples' must be a non-negative integer".

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace fpx::geometry {

/// The whole file's text (InputError "cannot read" when it cannot be opened).
std::string read_text_file(const std::string& path);
/// `text` parsed; it must be a JSON object.
nlohmann::json parse_json_object(const std::string& text, const std::string& file);

/// j[key]; `where` prefixes the key in messages ("localization.").
const nlohmann::json& json_member(const nlohmann::json& j, const std::string& key,
                                  const std::string& file, const std::string& where = "");
double json_number(const nlohmann::json& j, const std::string& key, const std::string& file,
                   const std::string& where = "");
std::size_t json_count(const nlohmann::json& j, const std::string& key, const std::string& file,
                       const std::string& where = "");
std::string json_text(const nlohmann::json& j, const std::string& key, const std::string& file,
                      const std::string& where = "");
bool json_bool(const nlohmann::json& j, const std::string& key, const std::string& file,
               const std::string& where = "");

}  // namespace fpx::geometry

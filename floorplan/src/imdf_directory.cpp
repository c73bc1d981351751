// An unpacked IMDF archive: one GeoJSON FeatureCollection per feature type.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/floorplan/geojson_reader.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_collection(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw geometry::InputError(file.string(), "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  json doc;
  try {
    doc = json::parse(buffer.str());
  } catch (const json::exception& e) {
    throw geometry::InputError(file.string(), std::string("malformed JSON: ") + e.what());
  }
  const auto features = doc.is_object() ? doc.find("features") : doc.end();
  if (!doc.is_object() || doc.value("type", json()) != "FeatureCollection" ||
      features == doc.end() || !features->is_array())
    throw geometry::InputError(file.string(), "expected a FeatureCollection with a features array");
  return doc;
}

}  // namespace

bool is_imdf_directory(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && (fs::is_regular_file(fs::path(path) / "level.geojson", ec) ||
                                        fs::is_regular_file(fs::path(path) / "unit.geojson", ec));
}

VectorInput read_imdf_directory(const std::string& directory, const GeoJsonConfig& config) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".geojson")
      files.push_back(entry.path());
  if (ec) throw geometry::InputError(directory, "cannot list the directory: " + ec.message());
  if (files.empty()) throw geometry::InputError(directory, "no .geojson file in the directory");
  std::sort(files.begin(), files.end());  // the same collection whatever the listing order
  json merged = {{"type", "FeatureCollection"}, {"features", json::array()}};
  for (const fs::path& file : files) {
    json doc = read_collection(file);
    for (json& feature : doc["features"]) {
      if (feature.is_object() && !feature.contains("feature_type"))
        feature["feature_type"] = file.stem().string();
      merged["features"].push_back(std::move(feature));
    }
  }
  return parse_geojson(merged.dump(), directory, config);
}

}  // namespace fpx::floorplan

#include "fpx/floorplan/import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fpx/floorplan/environment.hpp"
#include "fpx/floorplan/houseexpo_reader.hpp"
#include "fpx/floorplan/plan_json.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::floorplan {

using geometry::InputError;

std::optional<InputFormat> parse_input_format(const std::string& name) {
  for (InputFormat f :
       {InputFormat::kAuto, InputFormat::kRos, InputFormat::kImage, InputFormat::kHouseExpo,
        InputFormat::kDxf, InputFormat::kGeoJson, InputFormat::kPlan})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

const char* to_string(InputFormat format) {
  switch (format) {
    case InputFormat::kAuto:
      return "auto";
    case InputFormat::kRos:
      return "ros";
    case InputFormat::kImage:
      return "image";
    case InputFormat::kHouseExpo:
      return "houseexpo";
    case InputFormat::kDxf:
      return "dxf";
    case InputFormat::kGeoJson:
      return "geojson";
    case InputFormat::kPlan:
      return "plan";
  }
  return "?";
}

InputFormat detect_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") return InputFormat::kRos;
  if (ext == ".png" || ext == ".pgm" || ext == ".bmp" || ext == ".ppm" || ext == ".tif" ||
      ext == ".tiff" || ext == ".jpg" || ext == ".jpeg")
    return InputFormat::kImage;
  if (ext == ".dxf") return InputFormat::kDxf;
  if (ext == ".geojson") return InputFormat::kGeoJson;
  if (ext == ".json") {
    // Sniff the first few kilobytes for the distinguishing keys.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "no such file");
    std::string head(8192, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    if (head.find("\"fpx-plan\"") != std::string::npos) return InputFormat::kPlan;
    if (head.find("\"verts\"") != std::string::npos) return InputFormat::kHouseExpo;
    if (head.find("\"type\"") != std::string::npos) return InputFormat::kGeoJson;
    throw InputError(
        path, "unrecognised JSON: not an fpx plan, HouseExpo or GeoJSON file (use --format)");
  }
  throw InputError(path, "unknown file type '" + ext + "' (use --format)");
}

namespace {

Plan import_grid(const OccupancyGrid& grid, const ImportConfig& config, const std::string& path,
                 const std::string& format) {
  GridRegions regions = vectorize_grid(grid, config.grid, path);
  Plan plan = assemble_plan(std::move(regions.regions),
                            {config.start, config.min_other_region_width_m}, path);
  plan.source.format = format;
  plan.source.path = path;
  plan.source.resolution_m = grid.resolution_m;
  plan.source.notes.push_back(std::to_string(regions.free_cells) + " free cells of " +
                              std::to_string(grid.data.size()));
  if (regions.diagonal_contacts > 0)
    plan.source.notes.push_back(std::to_string(regions.diagonal_contacts) +
                                " corners where free cells touch only diagonally (kept)");
  if (regions.narrow_cells_removed > 0)
    plan.source.notes.push_back(
        std::to_string(regions.narrow_cells_removed) +
        " free cells closed in passages narrower than " +
        std::to_string(static_cast<int>(std::lround(config.grid.min_passage_width_m * 1000))) +
        " mm");
  return plan;
}

Plan import_vector(const VectorInput& input, const ImportConfig& config, const std::string& path,
                   const std::string& format) {
  Plan plan = assemble_plan(
      vector_free_regions(input, config.vector, path),
      {config.start ? config.start : input.start, config.min_other_region_width_m}, path);
  plan.obstacles = input.obstacles;
  plan.rooms = input.rooms;
  plan.source.format = format;
  plan.source.path = path;
  plan.source.notes.insert(plan.source.notes.end(), input.warnings.begin(), input.warnings.end());
  if (!input.units_note.empty())
    plan.source.notes.insert(plan.source.notes.begin(), input.units_note);
  return plan;
}

// GeoJSON plans grow their solids and openings by the reader's tolerance.
ImportConfig geojson_config(const ImportConfig& config) {
  ImportConfig c = config;
  c.vector.feature_tolerance_m = config.geojson.feature_tolerance_m;
  return c;
}

}  // namespace

namespace {

// A built-in environment name ("maze", "warehouse") works wherever a plan file does.
std::string resolve_input_path(const std::string& path_or_name) {
  std::string path = path_or_name;
  // A directory named like a built-in (a sweep's output `office/`) is not a plan.
  if (!geometry::is_file(path) && !is_imdf_directory(path))
    if (auto builtin = builtin_environment_path(path)) path = *builtin;
  if (!geometry::path_exists(path))
    throw InputError(path, "no such file (nor a built-in environment name)");
  return path;
}

}  // namespace

EnvironmentPlan import_environment(const std::string& path_or_name, const ImportConfig& config) {
  const std::string path = resolve_input_path(path_or_name);
  const InputFormat format = config.format != InputFormat::kAuto ? config.format
                             : is_imdf_directory(path)           ? InputFormat::kGeoJson
                                                                 : detect_format(path);
  EnvironmentPlan out;
  if (format == InputFormat::kRos && is_environment_yaml(path)) {
    out.environment = read_environment(path);
  } else {
    out.environment.name = std::filesystem::path(path).stem().string();
    out.environment.plan_path = path;
  }
  out.plan = import_plan(path, config);
  return out;
}

Plan import_plan(const std::string& path_or_name, const ImportConfig& config) {
  const std::string path = resolve_input_path(path_or_name);
  if ((config.format == InputFormat::kAuto || config.format == InputFormat::kGeoJson) &&
      is_imdf_directory(path))
    return import_vector(read_imdf_directory(path, config.geojson), geojson_config(config), path,
                         "imdf");
  const InputFormat format =
      config.format == InputFormat::kAuto ? detect_format(path) : config.format;
  switch (format) {
    case InputFormat::kRos: {
      if (is_environment_yaml(path)) {
        const Environment environment = read_environment(path);
        ImportConfig inner = config;
        inner.format = InputFormat::kAuto;
        Plan plan = import_plan(environment.plan_path, inner);
        plan.obstacles.insert(plan.obstacles.end(), environment.obstacles.begin(),
                              environment.obstacles.end());
        plan.source.notes.push_back("environment " + environment.name + " (" + path + ")");
        return plan;
      }
      return import_grid(load_ros_map(path, config.limits), config, path, "ros");
    }
    case InputFormat::kImage: {
      if (!config.image_resolution_m)
        throw InputError(path, "a bare image needs --resolution (metres per pixel)");
      MapMetadata metadata = config.image_metadata;
      metadata.resolution_m = *config.image_resolution_m;
      if (!std::isfinite(metadata.resolution_m) || metadata.resolution_m <= 0.0)
        throw InputError(path, "resolution must be a positive finite number");
      if (!metadata.origin.allFinite()) throw InputError(path, "origin must be finite");
      if (!(metadata.free_thresh < metadata.occupied_thresh))
        throw InputError(path,
                         "thresholds out of order: free_thresh must be below occupied_thresh");
      return import_grid(load_map_image(path, metadata, config.limits), config, path, "image");
    }
    case InputFormat::kHouseExpo:
      return import_vector(read_houseexpo(path), config, path, "houseexpo");
    case InputFormat::kDxf:
      return import_vector(read_dxf(path, config.dxf), config, path, "dxf");
    case InputFormat::kGeoJson:
      return import_vector(read_geojson(path, config.geojson), geojson_config(config), path,
                           "geojson");
    case InputFormat::kPlan:
      return read_plan_file(path);
    case InputFormat::kAuto:
      break;
  }
  throw InputError(path, "unknown format");
}

}  // namespace fpx::floorplan

#pragma once
// ROS map_server maps: a YAML description plus an image, loaded with the
// semantics that ROS 1 map_server and nav2 map_io share.

#include <cstdint>
#include <string>

#include "fpx/floorplan/occupancy_grid.hpp"

namespace fpx::floorplan {

/// How pixel values become cell values (map_server's `mode`).
enum class MapMode {
  kTrinary,  ///< occupied / free / unknown by the two thresholds (default)
  kScale,    ///< in-between values scaled to 0..100, alpha < 255 unknown
  kRaw,      ///< the gray value as is; values outside 0..100 unknown
};

/// The fields of a map_server YAML. Defaults are nav2's.
struct MapMetadata {
  std::string image;                      ///< image path as written in the YAML
  double resolution_m = 0.05;             ///< cell size [m]
  Eigen::Vector3d origin{0.0, 0.0, 0.0};  ///< lower-left corner pose: x [m], y [m], yaw [rad]
  bool negate = false;                    ///< true: dark pixels are free
  double occupied_thresh = 0.65;          ///< p above this is occupied [0..1]
  double free_thresh = 0.196;             ///< p below this is free [0..1]
  MapMode mode = MapMode::kTrinary;
};

/// Limits protecting against hostile or accidental huge inputs.
struct ImageLimits {
  std::uint64_t max_pixels = 200'000'000;  ///< refuse images with more pixels than this [px]
};

/// Parses and checks a map_server YAML (throws InputError naming the file and the field).
MapMetadata read_map_yaml(const std::string& yaml_path);

/// Loads the image of `metadata` (path relative to `base_dir` unless absolute)
/// into an occupancy grid as map_server does. `error_file` names the file in errors.
OccupancyGrid load_map_image(const std::string& image_path, const MapMetadata& metadata,
                             const ImageLimits& limits = {});

/// read_map_yaml + load_map_image with `image` resolved relative to the YAML.
OccupancyGrid load_ros_map(const std::string& yaml_path, const ImageLimits& limits = {});

/// The image path of a YAML resolved relative to the YAML's folder.
std::string resolve_image_path(const std::string& yaml_path, const std::string& image);

const char* to_string(MapMode mode);

}  // namespace fpx::floorplan

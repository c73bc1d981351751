#include "fpx/floorplan/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "environment_fields.hpp"
#include "fpx/floorplan/image_probe.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"
#include "fpx/geometry/stderr_capture.hpp"

namespace fpx::floorplan {

using geometry::InputError;

const char* to_string(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "?";
}

namespace {

double finite_number(const YAML::Node& node, const std::string& file, const std::string& key) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, "'" + key + "' is not a number");
  }
  if (!std::isfinite(value)) throw InputError(file, "'" + key + "' is not finite");
  return value;
}

}  // namespace

std::string resolve_image_path(const std::string& yaml_path, const std::string& image) {
  const std::filesystem::path p(image);
  if (p.is_absolute()) return image;
  return (std::filesystem::path(yaml_path).parent_path() / p).lexically_normal().string();
}

MapMetadata read_map_yaml(const std::string& yaml_path) {
  if (!geometry::is_file(yaml_path)) throw InputError(yaml_path, "no such file");
  const YAML::Node doc = load_yaml_file(yaml_path);
  if (!doc.IsMap()) throw InputError(yaml_path, "malformed map YAML: expected a mapping of keys");
  MapMetadata m;
  for (const char* key : {"image", "resolution", "origin"})
    if (!doc[key]) throw InputError(yaml_path, std::string("missing required key '") + key + "'");
  try {
    m.image = doc["image"].as<std::string>();
  } catch (const YAML::Exception&) {
    throw InputError(yaml_path, "'image' is not a string");
  }
  if (m.image.empty()) throw InputError(yaml_path, "'image' is empty");
  m.resolution_m = finite_number(doc["resolution"], yaml_path, "resolution");
  if (m.resolution_m <= 0.0) throw InputError(yaml_path, "'resolution' must be positive");
  const YAML::Node origin = doc["origin"];
  if (!origin.IsSequence() || origin.size() != 3)
    throw InputError(yaml_path, "'origin' must be [x, y, yaw]");
  for (int i = 0; i < 3; ++i) m.origin[i] = finite_number(origin[i], yaml_path, "origin");
  if (doc["negate"]) {
    try {
      m.negate = doc["negate"].as<int>() != 0;
    } catch (const YAML::Exception&) {
      try {
        m.negate = doc["negate"].as<bool>();
      } catch (const YAML::Exception&) {
        throw InputError(yaml_path, "'negate' must be 0, 1, true or false");
      }
    }
  }
  if (doc["occupied_thresh"])
    m.occupied_thresh = finite_number(doc["occupied_thresh"], yaml_path, "occupied_thresh");
  if (doc["free_thresh"])
    m.free_thresh = finite_number(doc["free_thresh"], yaml_path, "free_thresh");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0 || m.free_thresh < 0.0 ||
      m.free_thresh > 1.0)
    throw InputError(yaml_path, "thresholds must lie in [0, 1]");
  if (!(m.free_thresh < m.occupied_thresh))
    throw InputError(yaml_path,
                     "thresholds out of order: free_thresh " + std::to_string(m.free_thresh) +
                         " must be below occupied_thresh " + std::to_string(m.occupied_thresh));
  if (doc["mode"]) {
    const std::string mode = doc["mode"].as<std::string>("");
    if (mode == "trinary")
      m.mode = MapMode::kTrinary;
    else if (mode == "scale")
      m.mode = MapMode::kScale;
    else if (mode == "raw")
      m.mode = MapMode::kRaw;
    else
      throw InputError(yaml_path, "'mode' must be trinary, scale or raw, not '" + mode + "'");
  }
  return m;
}

namespace {

// ": Unexpected end of input stream" from OpenCV's "... error: (-2:Unspecified error)
// Unexpected end of input stream in function 'readBlock'"; empty when there is none.
std::string decoder_reason(const std::string& printed) {
  const auto start = printed.find("error) ");
  if (start == std::string::npos) return "";
  const auto end = printed.find(" in function", start);
  return ": " +
         printed.substr(start + 7, end == std::string::npos ? std::string::npos : end - start - 7);
}

}  // namespace

OccupancyGrid load_map_image(const std::string& image_path, const MapMetadata& metadata,
                             const ImageLimits& limits) {
  if (!geometry::is_file(image_path)) throw InputError(image_path, "image file not found");
  if (!sniff_image_format(image_path))
    throw InputError(image_path, "not an image fpx reads (PNG, PGM/PPM/PBM, BMP, JPEG or TIFF)");
  if (const auto size = probe_image_size(image_path)) {
    if (size->width == 0 || size->height == 0)
      throw InputError(image_path, "image is empty (0 pixels)");
    if (size->width * size->height > limits.max_pixels)
      throw InputError(image_path, "image has " + std::to_string(size->width * size->height) +
                                       " pixels, over the limit of " +
                                       std::to_string(limits.max_pixels) + " (raise --max-pixels)");
  }
  if (!png_chunks_fit(image_path))
    throw InputError(image_path, "corrupt PNG: a chunk is longer than the rest of the file");
  cv::Mat image;
  {
    // OpenCV reports decoder failures on std::cerr (and libpng on stderr): keep them
    // off the user's terminal and use them for the one-line error.
    const geometry::StderrCapture capture;
    try {
      image = cv::imread(image_path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      image.release();
    }
    if (image.empty())
      throw InputError(image_path, "cannot decode image" + decoder_reason(capture.text()));
  }
  if (std::uint64_t(image.total()) > limits.max_pixels)
    throw InputError(image_path, "image has " + std::to_string(image.total()) +
                                     " pixels, over the limit of " +
                                     std::to_string(limits.max_pixels));
  if (image.depth() != CV_8U && image.depth() != CV_16U)
    throw InputError(image_path, "unsupported pixel depth (need 8 or 16 bit)");
  const int channels = image.channels();
  if (channels != 1 && channels != 2 && channels != 3 && channels != 4)
    throw InputError(image_path, "unsupported channel count " + std::to_string(channels));

  OccupancyGrid grid;
  grid.width = image.cols;
  grid.height = image.rows;
  grid.resolution_m = metadata.resolution_m;
  grid.origin = metadata.origin;
  grid.data.assign(std::size_t(grid.width) * grid.height, OccupancyGrid::kUnknown);

  const double max_value = image.depth() == CV_8U ? 255.0 : 65535.0;
  const bool has_alpha = channels == 2 || channels == 4;
  const int color_channels = has_alpha ? channels - 1 : channels;
  const double occ_th = metadata.occupied_thresh, free_th = metadata.free_thresh;
  for (int r = 0; r < image.rows; ++r) {
    const int y = image.rows - 1 - r;  // image row 0 is the top; grid row 0 the bottom
    for (int c = 0; c < image.cols; ++c) {
      double channel[4] = {0, 0, 0, 0};
      if (image.depth() == CV_8U) {
        const unsigned char* p = image.ptr<unsigned char>(r) + std::size_t(c) * channels;
        for (int k = 0; k < channels; ++k) channel[k] = p[k];
      } else {
        const std::uint16_t* p = image.ptr<std::uint16_t>(r) + std::size_t(c) * channels;
        for (int k = 0; k < channels; ++k) channel[k] = p[k];
      }
      const double alpha = has_alpha ? channel[channels - 1] : max_value;
      // Trinary averages the alpha channel in with the colours (map_server's
      // long-standing behaviour); scale and raw average the colours only.
      const int averaged = (metadata.mode == MapMode::kTrinary) ? channels : color_channels;
      double sum = 0.0;
      for (int k = 0; k < averaged; ++k) sum += channel[k];
      const double shade = sum / averaged / max_value;           // brightness in [0, 1]
      const double occ = metadata.negate ? shade : 1.0 - shade;  // p = (255 - mean) / 255
      std::int8_t value = OccupancyGrid::kUnknown;
      switch (metadata.mode) {
        case MapMode::kTrinary:
          if (occ > occ_th)
            value = OccupancyGrid::kOccupied;
          else if (occ < free_th)
            value = OccupancyGrid::kFree;
          break;
        case MapMode::kScale:
          if (alpha < max_value)
            value = OccupancyGrid::kUnknown;
          else if (occ > occ_th)
            value = OccupancyGrid::kOccupied;
          else if (occ < free_th)
            value = OccupancyGrid::kFree;
          else
            value = std::int8_t(std::rint((occ - free_th) / (occ_th - free_th) * 100.0));
          break;
        case MapMode::kRaw: {
          const double raw = std::round(shade * 255.0);
          value = (raw >= 0.0 && raw <= 100.0) ? std::int8_t(raw) : OccupancyGrid::kUnknown;
          break;
        }
      }
      grid.data[std::size_t(y) * grid.width + c] = value;
    }
  }
  return grid;
}

OccupancyGrid load_ros_map(const std::string& yaml_path, const ImageLimits& limits) {
  const MapMetadata metadata = read_map_yaml(yaml_path);
  const std::string image = resolve_image_path(yaml_path, metadata.image);
  if (!geometry::is_file(image))
    throw InputError(yaml_path,
                     "image '" + metadata.image + "' not found (looked for " + image + ")");
  return load_map_image(image, metadata, limits);
}

}  // namespace fpx::floorplan

#pragma once
// An independent reading of a ROS map_server map for the route tests: the
// source image's pixels classified with the map's own thresholds, without any
// fpx import code (OpenCV reads the image, yaml-cpp the YAML), and a check of
// route polylines against it.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::test {

/// map_server's trinary classes.
enum class Occupancy : unsigned char { kFree, kUnknown, kOccupied };

struct SourceRaster {
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;
  geometry::Point2 origin{0.0, 0.0};  ///< pose of the lower-left pixel's corner [m] (yaw 0)
  std::vector<Occupancy> cells;       ///< row-major, image row 0 (the top) first

  /// The class of the pixel holding world point p; outside the image counts as occupied.
  Occupancy at(const geometry::Point2& p) const {
    const int col = static_cast<int>(std::floor((p.x() - origin.x()) / resolution_m));
    const int row_up = static_cast<int>(std::floor((p.y() - origin.y()) / resolution_m));
    if (col < 0 || col >= width || row_up < 0 || row_up >= height) return Occupancy::kOccupied;
    return cells[static_cast<std::size_t>(height - 1 - row_up) * width + col];
  }

  /// Distance from p to the nearest pixel (as a square) that is not free, up
  /// to `limit_m` (returned when none is closer) [m].
  double clearance(const geometry::Point2& p, double limit_m) const {
    const int reach = static_cast<int>(std::ceil(limit_m / resolution_m)) + 1;
    const double u = (p.x() - origin.x()) / resolution_m;
    const double v = (p.y() - origin.y()) / resolution_m;
    const int c0 = static_cast<int>(std::floor(u)), r0 = static_cast<int>(std::floor(v));
    double best = limit_m;
    for (int r = r0 - reach; r <= r0 + reach; ++r)
      for (int c = c0 - reach; c <= c0 + reach; ++c) {
        const bool inside = c >= 0 && c < width && r >= 0 && r < height;
        if (inside &&
            cells[static_cast<std::size_t>(height - 1 - r) * width + c] == Occupancy::kFree)
          continue;
        const double dx = std::max({c - u, 0.0, u - (c + 1)});
        const double dy = std::max({r - v, 0.0, v - (r + 1)});
        best = std::min(best, resolution_m * std::hypot(dx, dy));
      }
    return best;
  }
};

/// Trinary classification (map_server): p = (255 - mean of the colour channels) / 255,
/// or mean / 255 when negated; p > occupied_thresh occupied, p < free_thresh free.
inline SourceRaster read_source_raster(const std::filesystem::path& image, double resolution_m,
                                       const geometry::Point2& origin, double occupied_thresh,
                                       double free_thresh, bool negate) {
  cv::Mat m = cv::imread(image.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) throw std::runtime_error("cannot read " + image.string());
  SourceRaster r;
  r.width = m.cols;
  r.height = m.rows;
  r.resolution_m = resolution_m;
  r.origin = origin;
  const int channels = m.channels();
  const int colour = channels == 4 ? 3 : (channels == 2 ? 1 : channels);  // alpha not averaged
  const double full = m.depth() == CV_16U ? 65535.0 : 255.0;
  r.cells.reserve(static_cast<std::size_t>(m.rows) * m.cols);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      double sum = 0.0;
      for (int k = 0; k < colour; ++k) {
        const int idx = x * channels + k;
        sum += m.depth() == CV_16U ? m.ptr<unsigned short>(y)[idx] : m.ptr<unsigned char>(y)[idx];
      }
      const double mean = sum / colour / full;
      const double p = negate ? mean : 1.0 - mean;
      r.cells.push_back(p > occupied_thresh ? Occupancy::kOccupied
                        : p < free_thresh   ? Occupancy::kFree
                                            : Occupancy::kUnknown);
    }
  return r;
}

/// A map_server YAML (origin yaw must be 0) and its image.
inline SourceRaster read_source_map(const std::filesystem::path& yaml) {
  const YAML::Node n = YAML::LoadFile(yaml.string());
  const auto origin = n["origin"].as<std::vector<double>>();
  if (origin.size() < 2 || (origin.size() > 2 && origin[2] != 0.0))
    throw std::runtime_error("only maps without yaw");
  return read_source_raster(yaml.parent_path() / n["image"].as<std::string>(),
                            n["resolution"].as<double>(), {origin[0], origin[1]},
                            n["occupied_thresh"].as<double>(), n["free_thresh"].as<double>(),
                            n["negate"].as<int>(0) != 0);
}

struct RasterCheck {
  std::size_t samples = 0;       ///< points checked along the path [count]
  std::size_t occupied = 0;      ///< of which in an occupied pixel
  std::size_t unknown = 0;       ///< of which in an unknown pixel
  double min_clearance_m = 0.0;  ///< smallest distance to a pixel that is not free [m]
};

/// Samples `path` every `step_m` (vertices included) against the raster.
inline RasterCheck check_path(const SourceRaster& raster, const std::vector<geometry::Point2>& path,
                              double step_m, double clearance_limit_m) {
  RasterCheck out;
  out.min_clearance_m = clearance_limit_m;
  auto visit = [&](const geometry::Point2& p) {
    ++out.samples;
    const Occupancy o = raster.at(p);
    out.occupied += o == Occupancy::kOccupied;
    out.unknown += o == Occupancy::kUnknown;
    out.min_clearance_m = std::min(out.min_clearance_m, raster.clearance(p, clearance_limit_m));
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const geometry::Point2 d = path[i + 1] - path[i];
    const auto k = static_cast<std::size_t>(std::ceil(d.norm() / step_m));
    for (std::size_t j = 0; j < k; ++j) visit(path[i] + (static_cast<double>(j) / k) * d);
  }
  if (!path.empty()) visit(path.back());
  return out;
}

}  // namespace fpx::test

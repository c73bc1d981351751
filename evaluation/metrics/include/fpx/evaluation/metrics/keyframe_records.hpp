#pragma once
// The keyframe records of a run's keyframes.json (format "fpx-keyframes", the
// SLAM map handed to evaluation) and of a query set's queries.json (format
// "fpx-queries"), read back on the evaluation side. The formats are written
// by the explorer (explorer/README.md); evaluation reads files, not explorer
// types.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fpx/geometry/se3.hpp"

namespace fpx::evaluation {

struct MeasurementRecord {
  std::uint32_t landmark_id = 0;                  ///< [-]
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< measured position in the body frame [m]
  double sigma = 0.0;                             ///< nominal per-axis std [m]
  std::uint32_t word = 0;                         ///< appearance word (0: none, older logs) [-]
};

struct KeyframeRecord {
  std::uint32_t id = 0;
  double time = 0.0;                            ///< [s]
  geometry::SE3 T_O_B;                          ///< raw odometry
  geometry::SE3 T_W_B;                          ///< the estimate (the map's pose)
  geometry::SE3 T_W_B_true;                     ///< ground truth (evaluation only)
  std::vector<MeasurementRecord> measurements;  ///< sorted by landmark id
};

struct QueryRecord {
  std::uint32_t id = 0;
  std::vector<KeyframeRecord> keyframes;  ///< T_O_B: the query's own odometry
};

struct QuerySet {
  std::string environment;
  std::uint64_t world_seed = 0;
  std::uint64_t seed = 0;
  std::vector<QueryRecord> queries;
};

/// Reads keyframes.json; a missing file, another format or a malformed record
/// throws geometry::InputError(path, what).
std::vector<KeyframeRecord> read_keyframes_json(const std::string& path);
/// Reads queries.json, with the same errors.
QuerySet read_queries_json(const std::string& path);

}  // namespace fpx::evaluation

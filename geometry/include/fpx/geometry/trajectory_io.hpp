#pragma once
// Trajectory file formats.
//  - TUM:   "t tx ty tz qx qy qz qw" per line (spaces, tabs or commas), '#' comments.
//  - KITTI: 12 numbers per line, the 3x4 matrix [R | t] row-major; time = line index.
//  - EuRoC: groundtruth CSV "timestamp[ns], px, py, pz, qw, qx, qy, qz, ..." with a
//           '#' header; columns after the quaternion (velocity, biases) are ignored.
// Blank lines are skipped everywhere. Malformed content throws
// fpx::InputError(file, "line N: ...").

#include <iosfwd>
#include <string>
#include <string_view>

#include "fpx/geometry/trajectory.hpp"

namespace fpx::geometry {

enum class TrajectoryFormat { tum, kitti, euroc };

/// "tum", "kitti" or "euroc"; throws std::invalid_argument otherwise.
TrajectoryFormat parse_trajectory_format(std::string_view name);

/// Parsers of already opened streams; `name` is used in error messages.
Trajectory parse_tum(std::istream& in, const std::string& name);
Trajectory parse_kitti(std::istream& in, const std::string& name);
Trajectory parse_euroc(std::istream& in, const std::string& name);

/// Reads a file; a missing file or one without any pose is an InputError too.
Trajectory read_trajectory(const std::string& path, TrajectoryFormat format);
Trajectory read_tum(const std::string& path);
Trajectory read_kitti(const std::string& path);
Trajectory read_euroc(const std::string& path);

/// TUM text with a header comment; numbers in shortest round-trip form.
std::string format_tum(const Trajectory& trajectory);
/// Writes format_tum(trajectory) atomically.
void write_tum(const std::string& path, const Trajectory& trajectory);

}  // namespace fpx::geometry

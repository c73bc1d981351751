// Opening trajectory files and picking the parser.

#include "fpx/geometry/trajectory_io.hpp"

#include <fstream>
#include <stdexcept>

#include "fpx/geometry/input_error.hpp"

namespace fpx::geometry {

TrajectoryFormat parse_trajectory_format(std::string_view name) {
  if (name == "tum") return TrajectoryFormat::tum;
  if (name == "kitti") return TrajectoryFormat::kitti;
  if (name == "euroc") return TrajectoryFormat::euroc;
  throw std::invalid_argument("unknown trajectory format '" + std::string(name) +
                              "' (expected tum, kitti or euroc)");
}

Trajectory read_trajectory(const std::string& path, TrajectoryFormat format) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the trajectory file");
  Trajectory trajectory;
  switch (format) {
    case TrajectoryFormat::tum:
      trajectory = parse_tum(in, path);
      break;
    case TrajectoryFormat::kitti:
      trajectory = parse_kitti(in, path);
      break;
    case TrajectoryFormat::euroc:
      trajectory = parse_euroc(in, path);
      break;
  }
  if (in.bad()) throw InputError(path, "read error");
  if (trajectory.empty()) throw InputError(path, "the file contains no poses");
  return trajectory;
}

Trajectory read_tum(const std::string& path) {
  return read_trajectory(path, TrajectoryFormat::tum);
}
Trajectory read_kitti(const std::string& path) {
  return read_trajectory(path, TrajectoryFormat::kitti);
}
Trajectory read_euroc(const std::string& path) {
  return read_trajectory(path, TrajectoryFormat::euroc);
}

}  // namespace fpx::geometry

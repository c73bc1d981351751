// TUM RGB-D trajectory format: "timestamp tx ty tz qx qy qz qw".

#include <charconv>
#include <istream>
#include <sstream>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "line_parsing.hpp"

namespace fpx::geometry {
namespace {

void append_number(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, res.ptr);
}

}  // namespace

Trajectory parse_tum(std::istream& in, const std::string& name) {
  Trajectory trajectory;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    if (detail::is_blank_or_comment(line)) continue;
    const auto fields = detail::split_blanks(line);
    if (fields.size() != 8)
      throw InputError(name, detail::at_line(line_number) +
                                 "expected 8 numbers (t tx ty tz qx qy qz qw), got " +
                                 std::to_string(fields.size()) + " fields");
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = detail::parse_number(fields[k], name, line_number);
    const Eigen::Quaterniond q = detail::quaternion(v[7], v[4], v[5], v[6], name, line_number);
    detail::check_stamp_order(trajectory, v[0], name, line_number);
    trajectory.push_back(v[0], SE3(q, Eigen::Vector3d(v[1], v[2], v[3])));
  }
  return trajectory;
}

std::string format_tum(const Trajectory& trajectory) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const auto& pose = trajectory.poses[i];
    const Eigen::Quaterniond& q = pose.rotation;
    const double v[8] = {trajectory.stamps[i],
                         pose.translation.x(),
                         pose.translation.y(),
                         pose.translation.z(),
                         q.x(),
                         q.y(),
                         q.z(),
                         q.w()};
    for (int k = 0; k < 8; ++k) {
      if (k > 0) out.push_back(' ');
      append_number(out, v[k]);
    }
    out.push_back('\n');
  }
  return out;
}

void write_tum(const std::string& path, const Trajectory& trajectory) {
  write_file_atomically(path, format_tum(trajectory));
}

}  // namespace fpx::geometry

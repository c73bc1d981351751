// EuRoC MAV ground truth CSV: "#timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y,
// q_z, ..." (velocities and biases follow and are ignored).

#include <istream>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "line_parsing.hpp"

namespace fpx::geometry {

Trajectory parse_euroc(std::istream& in, const std::string& name) {
  Trajectory trajectory;
  std::string line;
  bool first_content_line = true;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    if (detail::is_blank_or_comment(line)) continue;
    const auto fields = detail::split_commas(line);
    // A header without the leading '#' ("timestamp,p_x,...") is accepted on the first line.
    if (first_content_line && !detail::is_number(fields.front())) {
      first_content_line = false;
      continue;
    }
    first_content_line = false;
    if (fields.size() < 8)
      throw InputError(
          name, detail::at_line(line_number) +
                    "expected at least 8 comma-separated numbers (t[ns], px, py, pz, qw, qx, qy, "
                    "qz), got " +
                    std::to_string(fields.size()) + " fields");
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = detail::parse_number(fields[k], name, line_number);
    const double stamp = v[0] / 1e9;  // ns -> s, as evo does
    const Eigen::Quaterniond q = detail::quaternion(v[4], v[5], v[6], v[7], name, line_number);
    detail::check_stamp_order(trajectory, stamp, name, line_number);
    trajectory.push_back(stamp, SE3(q, Eigen::Vector3d(v[1], v[2], v[3])));
  }
  return trajectory;
}

}  // namespace fpx::geometry

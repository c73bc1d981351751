// KITTI odometry poses: 12 numbers per line, [R | t] row-major; the pose index
// is used as the timestamp.

#include <istream>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "line_parsing.hpp"

namespace fpx::geometry {
namespace {

// Largest |R^T R - I| entry and |det R - 1| accepted for a rotation block read
// from text (KITTI files carry ~6 significant digits).
constexpr double kRotationTolerance = 1e-2;

}  // namespace

Trajectory parse_kitti(std::istream& in, const std::string& name) {
  Trajectory trajectory;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    if (detail::is_blank_or_comment(line)) continue;
    const auto fields = detail::split_blanks(line);
    if (fields.size() != 12)
      throw InputError(name, detail::at_line(line_number) +
                                 "expected 12 numbers (3x4 pose matrix, row-major), got " +
                                 std::to_string(fields.size()) + " fields");
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int k = 0; k < 12; ++k)
      m(k / 4, k % 4) = detail::parse_number(fields[k], name, line_number);
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    const double orthogonality =
        (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > kRotationTolerance || std::abs(r.determinant() - 1.0) > kRotationTolerance)
      throw InputError(name,
                       detail::at_line(line_number) + "the 3x3 block is not a rotation matrix");
    trajectory.push_back(static_cast<double>(trajectory.size()), SE3::from_matrix(m));
  }
  return trajectory;
}

}  // namespace fpx::geometry

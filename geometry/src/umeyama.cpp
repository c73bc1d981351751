#include "fpx/geometry/umeyama.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <string>

namespace fpx::geometry {
namespace {

// Relative size below which a singular value / correlation counts as zero.
constexpr double kRankTolerance = 1e-10;

void check_sizes(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                 Eigen::Index min_points) {
  if (source.cols() != target.cols())
    throw std::invalid_argument("alignment: " + std::to_string(source.cols()) +
                                " source points but " + std::to_string(target.cols()) +
                                " target points");
  if (source.cols() < min_points)
    throw DegenerateAlignment("alignment needs at least " + std::to_string(min_points) +
                              " point pairs, got " + std::to_string(source.cols()));
}

}  // namespace

Sim3 umeyama_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                       bool with_scale) {
  check_sizes(source, target, 3);
  const double n = static_cast<double>(source.cols());
  const Eigen::Vector3d mu_x = source.rowwise().mean();
  const Eigen::Vector3d mu_y = target.rowwise().mean();
  const Eigen::Matrix3Xd xc = source.colwise() - mu_x;
  const Eigen::Matrix3Xd yc = target.colwise() - mu_y;

  // Umeyama eq. (38): Sigma_xy = 1/n sum (y_i - mu_y)(x_i - mu_x)^T = U D V^T.
  const Eigen::Matrix3d sigma_xy = yc * xc.transpose() / n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma_xy, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();  // descending
  // The rotation is unique iff rank(Sigma_xy) >= 2 (m - 1 for m = 3).
  if (!(d(0) > 0.0) || d(1) <= kRankTolerance * d(0))
    throw DegenerateAlignment(
        "alignment is degenerate: the points are coincident or collinear, so the rotation is "
        "not determined");

  // Reflection fix, eq. (39)/(43): S = diag(1, 1, -1) when det(U) det(V) < 0.
  Eigen::Vector3d s(1.0, 1.0, 1.0);
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2) = -1.0;
  const Eigen::Matrix3d r = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();

  double c = 1.0;
  if (with_scale) {
    // Eq. (42): c = tr(D S) / sigma_x^2 with sigma_x^2 = 1/n sum |x_i - mu_x|^2.
    const double sigma_x2 = xc.squaredNorm() / n;
    c = d.dot(s) / sigma_x2;
  }
  // Eq. (41): t = mu_y - c R mu_x.
  return Sim3(c, r, mu_y - c * r * mu_x);
}

Sim3 position_yaw_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target) {
  check_sizes(source, target, 2);
  const Eigen::Vector3d mu_x = source.rowwise().mean();
  const Eigen::Vector3d mu_y = target.rowwise().mean();
  const Eigen::Matrix3Xd xc = source.colwise() - mu_x;
  const Eigen::Matrix3Xd yc = target.colwise() - mu_y;

  // With centred points, minimizing sum |y - Rz x|^2 maximizes
  //   sum y^T Rz x = cos(yaw) B + sin(yaw) A + const,
  // A = sum (y_y x_x - y_x x_y), B = sum (y_x x_x + y_y x_y), so yaw = atan2(A, B).
  const double a =
      (yc.row(1).array() * xc.row(0).array() - yc.row(0).array() * xc.row(1).array()).sum();
  const double b =
      (yc.row(0).array() * xc.row(0).array() + yc.row(1).array() * xc.row(1).array()).sum();
  const double magnitude = std::sqrt(xc.topRows<2>().squaredNorm() * yc.topRows<2>().squaredNorm());
  if (!(magnitude > 0.0) || std::hypot(a, b) <= kRankTolerance * magnitude)
    throw DegenerateAlignment(
        "yaw alignment is degenerate: the horizontal positions do not determine the yaw");
  const double yaw = std::atan2(a, b);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Sim3(1.0, r, mu_y - r * mu_x);
}

}  // namespace fpx::geometry

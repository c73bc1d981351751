#include "fpx/explorer/sim/pose_graph.hpp"

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace fpx::explorer {
namespace {

double wrap(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// Whitened residual of one edge:
//   r_t = (Rz(yaw_i)^T (p_j - p_i) - t_ij) / sigma_t,
//   r_y = wrap(yaw_j - yaw_i - yaw_ij) / sigma_yaw, wrap via atan2(sin, cos).
struct EdgeCost {
  Eigen::Vector3d t;
  double yaw;
  Eigen::Vector3d inv_sigma_t;
  double inv_sigma_yaw;

  template <typename T>
  bool operator()(const T* pi, const T* yi, const T* pj, const T* yj, T* r) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T c = cos(yi[0]), s = sin(yi[0]);
    const T dx = pj[0] - pi[0], dy = pj[1] - pi[1], dz = pj[2] - pi[2];
    r[0] = (c * dx + s * dy - t.x()) * inv_sigma_t.x();
    r[1] = (-s * dx + c * dy - t.y()) * inv_sigma_t.y();
    r[2] = (dz - t.z()) * inv_sigma_t.z();
    const T e = yj[0] - yi[0] - yaw;
    r[3] = atan2(sin(e), cos(e)) * inv_sigma_yaw;
    return true;
  }
};

}  // namespace

double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

Pose4 to_pose4(const geometry::SE3& pose) {
  return {pose.translation, yaw_of(pose.rotation_matrix())};
}

PoseGraphEdge relative_edge(std::uint32_t i, std::uint32_t j, const Pose4& a, const Pose4& b) {
  PoseGraphEdge e;
  e.i = i;
  e.j = j;
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const Eigen::Vector3d d = b.position - a.position;
  e.t_ij = Eigen::Vector3d(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  e.yaw_ij = wrap(b.yaw - a.yaw);
  return e;
}

geometry::SE3 apply_pose4(const geometry::SE3& pose, const Pose4& p) {
  const double dyaw = p.yaw - yaw_of(pose.rotation_matrix());
  const Eigen::Quaterniond rz(Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()));
  return geometry::SE3(rz * pose.rotation, p.position);
}

PoseGraphResult optimize_pose_graph(std::vector<Pose4>& poses,
                                    const std::vector<PoseGraphEdge>& edges,
                                    const PoseGraphConfig& config, std::uint32_t first_free) {
  PoseGraphResult result;
  if (poses.empty()) return result;
  first_free = std::max<std::uint32_t>(first_free, 1);
  ceres::Problem problem;
  for (const PoseGraphEdge& e : edges) {
    if (e.i >= poses.size() || e.j >= poses.size() || e.i == e.j)
      throw std::invalid_argument("optimize_pose_graph: edge with a bad node index");
    if (e.i < first_free && e.j < first_free) continue;
    if (!(e.sigma_translation.minCoeff() > 0.0) || !(e.sigma_yaw > 0.0))
      throw std::invalid_argument("optimize_pose_graph: edge sigmas must be > 0");
    // Ceres takes ownership of cost and loss (Problem::Options defaults), so
    // they are released from unique_ptrs into it.
    auto cost = std::make_unique<ceres::AutoDiffCostFunction<EdgeCost, 4, 3, 1, 3, 1>>(
        std::make_unique<EdgeCost>(
            EdgeCost{e.t_ij, e.yaw_ij, e.sigma_translation.cwiseInverse(), 1.0 / e.sigma_yaw})
            .release());
    std::unique_ptr<ceres::LossFunction> loss;
    if (e.robust) loss = std::make_unique<ceres::HuberLoss>(config.huber_threshold);
    problem.AddResidualBlock(cost.release(), loss.release(), poses[e.i].position.data(),
                             &poses[e.i].yaw, poses[e.j].position.data(), &poses[e.j].yaw);
  }
  for (std::uint32_t k = 0; k < first_free && k < poses.size(); ++k)
    if (problem.HasParameterBlock(poses[k].position.data())) {
      problem.SetParameterBlockConstant(poses[k].position.data());
      problem.SetParameterBlockConstant(&poses[k].yaw);
    }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = config.max_iterations;
  options.function_tolerance = config.function_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.usable = summary.IsSolutionUsable();
  for (Pose4& p : poses) p.yaw = wrap(p.yaw);
  return result;
}

}  // namespace fpx::explorer

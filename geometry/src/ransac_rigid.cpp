#include "fpx/geometry/ransac_rigid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fpx/geometry/portable_random.hpp"
#include "fpx/geometry/umeyama.hpp"

namespace fpx::geometry {
namespace {

SE3 rigid_fit(const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b) {
  const Sim3 s = umeyama_alignment(p_b, p_a, false);
  return SE3(s.rotation, s.translation);
}

std::size_t count_inliers(const SE3& T, const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b,
                          double threshold, std::vector<std::uint8_t>* mask) {
  const Eigen::Matrix3d R = T.rotation_matrix();
  const double t2 = threshold * threshold;
  std::size_t n = 0;
  for (Eigen::Index k = 0; k < p_a.cols(); ++k) {
    const bool in = (p_a.col(k) - (R * p_b.col(k) + T.translation)).squaredNorm() < t2;
    if (mask) (*mask)[std::size_t(k)] = in ? 1 : 0;
    n += in ? 1 : 0;
  }
  return n;
}

}  // namespace

RigidFit ransac_rigid(const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b,
                      const RansacRigidConfig& config, std::mt19937_64& rng) {
  RigidFit out;
  const Eigen::Index n = p_a.cols();
  if (n < 3 || p_b.cols() != n) return out;
  std::size_t best = 0;
  SE3 best_T;
  Eigen::Matrix3Xd sa(3, 3), sb(3, 3);
  for (int it = 0; it < config.iterations; ++it) {
    // Three distinct indices.
    std::uint64_t idx[3];
    idx[0] = uniform_index(rng, std::uint64_t(n));
    do idx[1] = uniform_index(rng, std::uint64_t(n));
    while (idx[1] == idx[0]);
    do idx[2] = uniform_index(rng, std::uint64_t(n));
    while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) {
      sa.col(k) = p_a.col(Eigen::Index(idx[k]));
      sb.col(k) = p_b.col(Eigen::Index(idx[k]));
    }
    SE3 T;
    try {
      T = rigid_fit(sa, sb);
    } catch (const DegenerateAlignment&) {
      continue;  // collinear sample
    }
    const std::size_t inl = count_inliers(T, p_a, p_b, config.inlier_threshold, nullptr);
    if (inl > best) {
      best = inl;
      best_T = T;
    }
  }
  if (best < 3) return out;
  out.inlier_mask.assign(std::size_t(n), 0);
  count_inliers(best_T, p_a, p_b, config.inlier_threshold, &out.inlier_mask);
  // Refit on the inliers, then recount with the refined transform.
  Eigen::Matrix3Xd ia(3, Eigen::Index(best)), ib(3, Eigen::Index(best));
  Eigen::Index m = 0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (out.inlier_mask[std::size_t(k)]) {
      ia.col(m) = p_a.col(k);
      ib.col(m) = p_b.col(k);
      ++m;
    }
  try {
    out.T_a_b = rigid_fit(ia, ib);
  } catch (const DegenerateAlignment&) {
    return out;
  }
  out.inliers = count_inliers(out.T_a_b, p_a, p_b, config.inlier_threshold, &out.inlier_mask);
  double se = 0.0;
  const Eigen::Matrix3d R = out.T_a_b.rotation_matrix();
  for (Eigen::Index k = 0; k < n; ++k)
    if (out.inlier_mask[std::size_t(k)])
      se += (p_a.col(k) - (R * p_b.col(k) + out.T_a_b.translation)).squaredNorm();
  out.inlier_rmse = out.inliers > 0 ? std::sqrt(se / double(out.inliers)) : 0.0;
  out.ok = out.inliers >= config.min_inliers &&
           double(out.inliers) >= config.min_inlier_ratio * double(n);
  return out;
}

}  // namespace fpx::geometry

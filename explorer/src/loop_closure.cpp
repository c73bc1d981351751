#include "fpx/explorer/loop_closure.hpp"

#include <algorithm>
#include <cmath>

#include "fpx/geometry/umeyama.hpp"
#include "random_draws.hpp"

namespace fpx::explorer {
namespace {

geometry::SE3 rigid_fit(const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b) {
  const geometry::Sim3 s = geometry::umeyama_alignment(p_b, p_a, false);
  return geometry::SE3(s.rotation, s.translation);
}

std::size_t count_inliers(const geometry::SE3& T, const Eigen::Matrix3Xd& p_a,
                          const Eigen::Matrix3Xd& p_b, double threshold,
                          std::vector<std::uint8_t>* mask) {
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

RelativePoseEstimate ransac_relative_pose(const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b,
                                          const LoopClosureConfig& config, std::mt19937_64& rng) {
  RelativePoseEstimate out;
  const Eigen::Index n = p_a.cols();
  if (n < 3 || p_b.cols() != n) return out;
  std::size_t best = 0;
  geometry::SE3 best_T;
  Eigen::Matrix3Xd sa(3, 3), sb(3, 3);
  for (int it = 0; it < config.ransac_iterations; ++it) {
    // Three distinct indices.
    std::uint64_t idx[3];
    idx[0] = detail::uniform_index(rng, std::uint64_t(n));
    do idx[1] = detail::uniform_index(rng, std::uint64_t(n));
    while (idx[1] == idx[0]);
    do idx[2] = detail::uniform_index(rng, std::uint64_t(n));
    while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) {
      sa.col(k) = p_a.col(Eigen::Index(idx[k]));
      sb.col(k) = p_b.col(Eigen::Index(idx[k]));
    }
    geometry::SE3 T;
    try {
      T = rigid_fit(sa, sb);
    } catch (const geometry::DegenerateAlignment&) {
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
  } catch (const geometry::DegenerateAlignment&) {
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

void shared_measurements(const Keyframe& a, const Keyframe& b, Eigen::Matrix3Xd& p_a,
                         Eigen::Matrix3Xd& p_b) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::size_t i = 0, j = 0;
  while (i < a.measurements.size() && j < b.measurements.size()) {
    const std::uint32_t ia = a.measurements[i].landmark_id, ib = b.measurements[j].landmark_id;
    if (ia < ib) {
      ++i;
    } else if (ib < ia) {
      ++j;
    } else {
      pairs.emplace_back(i++, j++);
    }
  }
  p_a.resize(3, Eigen::Index(pairs.size()));
  p_b.resize(3, Eigen::Index(pairs.size()));
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    p_a.col(Eigen::Index(k)) = a.measurements[pairs[k].first].p_B;
    p_b.col(Eigen::Index(k)) = b.measurements[pairs[k].second].p_B;
  }
}

void LoopCandidateIndex::add(const Keyframe& keyframe) {
  for (const LandmarkMeasurement& m : keyframe.measurements) {
    if (m.landmark_id >= keyframes_of_landmark_.size())
      keyframes_of_landmark_.resize(std::size_t(m.landmark_id) + 1);
    keyframes_of_landmark_[m.landmark_id].push_back(keyframe.id);
  }
}

std::optional<std::uint32_t> LoopCandidateIndex::best_candidate(
    const Keyframe& query, const std::vector<Keyframe>& keyframes,
    const LoopClosureConfig& config) {
  if (query.id < config.min_keyframe_gap) return std::nullopt;
  const std::uint32_t newest_allowed = query.id - config.min_keyframe_gap;
  if (counts_.size() < keyframes.size()) counts_.resize(keyframes.size(), 0);
  touched_.clear();
  for (const LandmarkMeasurement& m : query.measurements) {
    if (m.landmark_id >= keyframes_of_landmark_.size()) continue;
    for (const std::uint32_t k : keyframes_of_landmark_[m.landmark_id]) {
      if (k > newest_allowed) break;  // lists are in keyframe order
      if (query.time - keyframes[k].time < config.min_time_gap) continue;
      if (counts_[k]++ == 0) touched_.push_back(k);
    }
  }
  std::optional<std::uint32_t> best;
  std::uint32_t best_count = 0;
  for (const std::uint32_t k : touched_) {
    if (counts_[k] > best_count || (counts_[k] == best_count && best && k < *best)) {
      best_count = counts_[k];
      best = k;
    }
    counts_[k] = 0;
  }
  if (best_count < config.min_shared_landmarks) return std::nullopt;
  return best;
}

}  // namespace fpx::explorer

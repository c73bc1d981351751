#include "fpx/explorer/loop_closure.hpp"

#include <algorithm>
#include <cmath>

namespace fpx::explorer {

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

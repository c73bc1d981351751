#include "fpx/explorer/sim/loop_closure.hpp"

#include <algorithm>
#include <cmath>

#include "fpx/geometry/word_matching.hpp"

namespace fpx::explorer {

namespace {

// Index pairs of measurements with the same landmark id (both lists sorted by id).
std::vector<std::pair<std::size_t, std::size_t>> same_ids(const Keyframe& a, const Keyframe& b) {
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
  return pairs;
}

std::vector<std::uint32_t> words_of(const Keyframe& k) {
  std::vector<std::uint32_t> w;
  w.reserve(k.measurements.size());
  for (const LandmarkMeasurement& m : k.measurements) w.push_back(m.word);
  return w;
}

}  // namespace

void shared_measurements(const Keyframe& a, const Keyframe& b, Eigen::Matrix3Xd& p_a,
                         Eigen::Matrix3Xd& p_b, LoopMatch match,
                         std::vector<std::uint8_t>* same_landmark) {
  const auto pairs = match == LoopMatch::kLandmarkId
                         ? same_ids(a, b)
                         : geometry::match_unique_words(words_of(a), words_of(b));
  p_a.resize(3, Eigen::Index(pairs.size()));
  p_b.resize(3, Eigen::Index(pairs.size()));
  if (same_landmark) same_landmark->clear();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const LandmarkMeasurement& ma = a.measurements[pairs[k].first];
    const LandmarkMeasurement& mb = b.measurements[pairs[k].second];
    p_a.col(Eigen::Index(k)) = ma.p_B;
    p_b.col(Eigen::Index(k)) = mb.p_B;
    if (same_landmark) same_landmark->push_back(ma.landmark_id == mb.landmark_id);
  }
}

bool passes_prior_gate(const geometry::SE3& predicted, const geometry::SE3& fitted,
                       double chain_var_xy, const LoopClosureConfig& config) {
  if (!(config.gate_sigmas > 0.0)) return true;
  const double limit =
      config.gate_sigmas * std::sqrt(std::max(0.0, chain_var_xy)) + config.gate_min_m;
  return (predicted.translation - fitted.translation).norm() <= limit;
}

void LoopCandidateIndex::add(const Keyframe& keyframe) {
  for (const LandmarkMeasurement& m : keyframe.measurements) {
    if (match_ == LoopMatch::kWord) {
      auto& list = keyframes_of_word_[m.word];
      if (list.empty() || list.back() != keyframe.id) list.push_back(keyframe.id);
      continue;
    }
    if (m.landmark_id >= keyframes_of_landmark_.size())
      keyframes_of_landmark_.resize(std::size_t(m.landmark_id) + 1);
    keyframes_of_landmark_[m.landmark_id].push_back(keyframe.id);
  }
}

const std::vector<std::uint32_t>* LoopCandidateIndex::keyframes_of(std::uint32_t key) const {
  if (match_ == LoopMatch::kWord) {
    const auto it = keyframes_of_word_.find(key);
    return it == keyframes_of_word_.end() ? nullptr : &it->second;
  }
  return key < keyframes_of_landmark_.size() ? &keyframes_of_landmark_[key] : nullptr;
}

std::optional<std::uint32_t> LoopCandidateIndex::best_candidate(
    const Keyframe& query, const std::vector<Keyframe>& keyframes,
    const LoopClosureConfig& config) {
  if (query.id < config.min_keyframe_gap) return std::nullopt;
  const std::uint32_t newest_allowed = query.id - config.min_keyframe_gap;
  if (counts_.size() < keyframes.size()) counts_.resize(keyframes.size(), 0);
  touched_.clear();
  // Each distinct key of the query once (ids are distinct already).
  keys_.clear();
  for (const LandmarkMeasurement& m : query.measurements) keys_.push_back(match_key(m, match_));
  if (match_ == LoopMatch::kWord) {
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  }
  for (const std::uint32_t key : keys_) {
    const std::vector<std::uint32_t>* list = keyframes_of(key);
    if (!list) continue;
    for (const std::uint32_t k : *list) {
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

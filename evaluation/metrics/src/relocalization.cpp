#include "fpx/evaluation/metrics/relocalization.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "fpx/evaluation/metrics/statistics.hpp"
#include "fpx/geometry/umeyama.hpp"
#include "fpx/geometry/word_matching.hpp"

namespace fpx::evaluation {
namespace {

// A viewpoint of a landmark: the unit direction from the landmark to the
// camera and the distance, both from the truth (appearance is physical: a
// descriptor matches when the camera really looks from a similar place).
struct Viewpoint {
  std::uint32_t keyframe = 0;
  Eigen::Vector3f direction = Eigen::Vector3f::Zero();
  float distance = 0.0f;
};

Viewpoint viewpoint_of(const KeyframeRecord& kf, std::uint32_t index, const MeasurementRecord& m) {
  const Eigen::Vector3d ray_W = kf.T_W_B_true.rotation_matrix() * m.p_B;  // camera -> landmark
  Viewpoint v;
  v.keyframe = index;
  v.distance = static_cast<float>(ray_W.norm());
  v.direction = (-ray_W / std::max(ray_W.norm(), 1e-9)).cast<float>();
  return v;
}

// The landmarks of the map: positions placed from the optimized keyframe
// poses and the viewpoints, in compressed rows by landmark id.
class LandmarkMap {
 public:
  LandmarkMap(const std::vector<KeyframeRecord>& keyframes, std::size_t min_observations) {
    struct Entry {
      std::uint32_t landmark;
      Viewpoint view;
      Eigen::Vector3d p_W;
    };
    std::vector<Entry> entries;
    std::uint32_t max_id = 0;
    for (std::size_t k = 0; k < keyframes.size(); ++k)
      for (const MeasurementRecord& m : keyframes[k].measurements) {
        entries.push_back({m.landmark_id, viewpoint_of(keyframes[k], std::uint32_t(k), m),
                           keyframes[k].T_W_B * m.p_B});
        max_id = std::max(max_id, m.landmark_id);
      }
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.landmark < b.landmark; });
    offsets_.assign(entries.empty() ? 1 : std::size_t(max_id) + 2, 0);
    position_.assign(offsets_.size() - 1, Eigen::Vector3d::Zero());
    std::vector<double> axis;
    for (std::size_t a = 0; a < entries.size();) {
      std::size_t b = a;
      while (b < entries.size() && entries[b].landmark == entries[a].landmark) ++b;
      const std::uint32_t id = entries[a].landmark;
      if (b - a >= min_observations) {
        ++landmarks_;
        // Per-axis median: robust to the few outlier measurements.
        for (int d = 0; d < 3; ++d) {
          axis.clear();
          for (std::size_t k = a; k < b; ++k) axis.push_back(entries[k].p_W[d]);
          std::nth_element(axis.begin(), axis.begin() + long(axis.size() / 2), axis.end());
          position_[id][d] = axis[axis.size() / 2];
        }
        for (std::size_t k = a; k < b; ++k) views_.push_back(entries[k].view);
      }
      offsets_[std::size_t(id) + 1] = static_cast<std::uint32_t>(views_.size());
      a = b;
    }
    for (std::size_t i = 1; i < offsets_.size(); ++i)
      offsets_[i] = std::max(offsets_[i], offsets_[i - 1]);
  }

  std::size_t landmarks() const { return landmarks_; }
  bool has(std::uint32_t id) const {
    return std::size_t(id) + 1 < offsets_.size() && offsets_[id + 1] > offsets_[id];
  }
  const Eigen::Vector3d& position(std::uint32_t id) const { return position_[id]; }
  const Viewpoint* views_begin(std::uint32_t id) const { return views_.data() + offsets_[id]; }
  const Viewpoint* views_end(std::uint32_t id) const { return views_.data() + offsets_[id + 1]; }

 private:
  std::vector<std::uint32_t> offsets_;
  std::vector<Eigen::Vector3d> position_;
  std::vector<Viewpoint> views_;
  std::size_t landmarks_ = 0;
};

bool similar_viewpoint(const LandmarkMap& map, std::uint32_t id, const Viewpoint& q,
                       double cos_max_angle, double max_ratio) {
  for (const Viewpoint* v = map.views_begin(id); v != map.views_end(id); ++v) {
    const double ratio = double(q.distance) / std::max(double(v->distance), 1e-9);
    if (ratio > max_ratio || ratio < 1.0 / max_ratio) continue;
    if (double(q.direction.dot(v->direction)) >= cos_max_angle) return true;
  }
  return false;
}

struct Edge {
  std::size_t keyframe = 0;  // index in the query
  Eigen::Vector3d p_M = Eigen::Vector3d::Zero();
  std::size_t inliers = 0;
};

QueryLocalization finish_query(QueryLocalization out, const std::vector<Edge>& edges,
                               const QueryRecord& query, const RelocalizationConfig& config);

QueryLocalization localize_query(const LandmarkMap& map,
                                 const std::vector<KeyframeRecord>& map_keyframes,
                                 const QueryRecord& query, const RelocalizationConfig& config) {
  QueryLocalization out;
  out.id = query.id;
  out.keyframes = query.keyframes.size();
  const double cos_max = std::cos(config.max_view_angle_rad);
  std::vector<Edge> edges;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint32_t> votes(map_keyframes.size(), 0);
  std::vector<std::uint32_t> touched;
  for (std::size_t k = 0; k < query.keyframes.size(); ++k) {
    const KeyframeRecord& kf = query.keyframes[k];
    ids.clear();
    for (const MeasurementRecord& m : kf.measurements)
      if (map.has(m.landmark_id) && similar_viewpoint(map, m.landmark_id, viewpoint_of(kf, 0, m),
                                                      cos_max, config.max_distance_ratio))
        ids.push_back(m.landmark_id);
    if (ids.size() < config.min_matches) continue;
    Eigen::Matrix3Xd p_M(3, Eigen::Index(ids.size())), p_B(3, Eigen::Index(ids.size()));
    std::size_t c = 0;
    for (const MeasurementRecord& m : kf.measurements)
      if (c < ids.size() && m.landmark_id == ids[c]) {
        p_M.col(Eigen::Index(c)) = map.position(m.landmark_id);
        p_B.col(Eigen::Index(c)) = m.p_B;
        ++c;
      }
    // Draws of query q, keyframe k: independent of the evaluation order.
    std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ULL + (std::uint64_t(query.id) << 20) + k);
    const geometry::RigidFit fit = geometry::ransac_rigid(p_M, p_B, config.ransac, rng);
    if (!fit.ok) continue;
    ++out.fits;
    // The edge goes to the map keyframe that saw most of the inliers (by id
    // every inlier is the right landmark: no wrong place).
    touched.clear();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (!fit.inlier_mask[i]) continue;
      for (const Viewpoint* v = map.views_begin(ids[i]); v != map.views_end(ids[i]); ++v)
        if (votes[v->keyframe]++ == 0) touched.push_back(v->keyframe);
    }
    std::uint32_t best = 0, best_votes = 0;
    for (const std::uint32_t t : touched) {
      if (votes[t] > best_votes || (votes[t] == best_votes && t < best)) {
        best = t;
        best_votes = votes[t];
      }
      votes[t] = 0;
    }
    const Eigen::Vector3d& p = fit.T_a_b.translation;
    if ((p - map_keyframes[best].T_W_B.translation).norm() > config.d_thresh_m) continue;
    edges.push_back({k, p, fit.inliers});
    out.inliers += fit.inliers;
  }
  return finish_query(std::move(out), edges, query, config);
}

// With min_edges edges the query is localized: its odometry aligned onto the
// edges' map positions, its error the mean distance of its keyframes to the truth.
QueryLocalization finish_query(QueryLocalization out, const std::vector<Edge>& edges,
                               const QueryRecord& query, const RelocalizationConfig& config) {
  out.edges = edges.size();
  if (edges.size() < config.min_edges) return out;
  Eigen::Matrix3Xd source(3, Eigen::Index(edges.size())), target(3, Eigen::Index(edges.size()));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    source.col(Eigen::Index(e)) = query.keyframes[edges[e].keyframe].T_O_B.translation;
    target.col(Eigen::Index(e)) = edges[e].p_M;
  }
  geometry::Sim3 S;
  try {
    S = estimate_alignment(source, target, config.alignment);
  } catch (const geometry::DegenerateAlignment&) {
    return out;  // the edges do not fix the alignment: not localized
  }
  double sum = 0.0;
  for (const KeyframeRecord& kf : query.keyframes)
    sum += (S * kf.T_O_B.translation - kf.T_W_B_true.translation).norm();
  out.localized = true;
  out.error_m = sum / double(query.keyframes.size());
  return out;
}

std::vector<std::uint32_t> words_of(const KeyframeRecord& k) {
  std::vector<std::uint32_t> w;
  w.reserve(k.measurements.size());
  for (const MeasurementRecord& m : k.measurements) w.push_back(m.word);
  return w;
}

// The map as the appearance matcher sees it: an inverted word index over its
// keyframes.
struct WordMap {
  const LandmarkMap& landmarks;
  const std::vector<KeyframeRecord>& keyframes;
  geometry::WordIndex index;
  WordMap(const LandmarkMap& l, const std::vector<KeyframeRecord>& k) : landmarks(l), keyframes(k) {
    for (std::size_t i = 0; i < k.size(); ++i) index.add(std::uint32_t(i), words_of(k[i]));
  }
};

struct WordFit {
  geometry::RigidFit fit;
  std::uint32_t keyframe = 0;
  bool wrong_place = false;
};

// The best fit of query keyframe `kf` against the map keyframes sharing the
// most words with it. Map points are the map's landmarks where it has them
// (its own tracks), else the candidate keyframe's measurement.
// `wrong_place_candidates` counts the candidates tried whose word pairs are
// mostly not one true landmark (evaluation only).
std::optional<WordFit> fit_by_words(const WordMap& map, const KeyframeRecord& kf,
                                    const RelocalizationConfig& config, std::mt19937_64& rng,
                                    std::size_t& wrong_place_candidates) {
  const std::vector<std::uint32_t> words = words_of(kf);
  const auto ranked =
      map.index.ranked(words, config.min_matches, [](std::uint32_t) { return true; });
  std::optional<WordFit> best;
  for (std::size_t c = 0; c < std::min(ranked.size(), config.word_candidates); ++c) {
    const KeyframeRecord& m = map.keyframes[ranked[c].first];
    const auto pairs = geometry::match_unique_words(words_of(m), words);
    if (pairs.size() < config.min_matches) continue;
    Eigen::Matrix3Xd p_M(3, Eigen::Index(pairs.size())), p_B(3, Eigen::Index(pairs.size()));
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const MeasurementRecord& mm = m.measurements[pairs[i].first];
      p_M.col(Eigen::Index(i)) = map.landmarks.has(mm.landmark_id)
                                     ? map.landmarks.position(mm.landmark_id)
                                     : Eigen::Vector3d(m.T_W_B * mm.p_B);
      p_B.col(Eigen::Index(i)) = kf.measurements[pairs[i].second].p_B;
    }
    std::size_t same = 0;  // evaluation only
    for (const auto& [i, j] : pairs)
      same += m.measurements[i].landmark_id == kf.measurements[j].landmark_id;
    const bool wrong_place = double(same) < config.wrong_place_pair_share * double(pairs.size());
    wrong_place_candidates += wrong_place;
    const geometry::RigidFit fit = geometry::ransac_rigid(p_M, p_B, config.ransac, rng);
    if (!fit.ok || (best && fit.inliers <= best->fit.inliers)) continue;
    best = WordFit{fit, ranked[c].first, wrong_place};
  }
  return best;
}

QueryLocalization localize_by_words(const WordMap& map, const QueryRecord& query,
                                    const RelocalizationConfig& config) {
  QueryLocalization out;
  out.id = query.id;
  out.keyframes = query.keyframes.size();
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < query.keyframes.size(); ++k) {
    std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ULL + (std::uint64_t(query.id) << 20) + k);
    const auto fit = fit_by_words(map, query.keyframes[k], config, rng, out.wrong_place_candidates);
    if (!fit) continue;
    ++out.fits;
    out.wrong_place_fits += fit->wrong_place;
    const Eigen::Vector3d& p = fit->fit.T_a_b.translation;
    if ((p - map.keyframes[fit->keyframe].T_W_B.translation).norm() > config.d_thresh_m) continue;
    out.wrong_place_edges += fit->wrong_place;
    edges.push_back({k, p, fit->fit.inliers});
    out.inliers += fit->fit.inliers;
  }
  return finish_query(std::move(out), edges, query, config);
}

}  // namespace

RelocMatch detect_match(const std::vector<KeyframeRecord>& keyframes) {
  for (const KeyframeRecord& k : keyframes)
    for (const MeasurementRecord& m : k.measurements)
      if (m.word != 0) return RelocMatch::kWord;
  return RelocMatch::kLandmarkId;
}

RelocMatch detect_match(const QuerySet& queries) {
  for (const QueryRecord& q : queries.queries)
    if (detect_match(q.keyframes) == RelocMatch::kWord) return RelocMatch::kWord;
  return RelocMatch::kLandmarkId;
}

RelocalizationResult evaluate_relocalization(const std::vector<KeyframeRecord>& map_keyframes,
                                             const QuerySet& queries,
                                             const RelocalizationConfig& config) {
  RelocalizationResult result;
  const LandmarkMap map(map_keyframes, config.min_observations);
  result.map_keyframes = map_keyframes.size();
  result.map_landmarks = map.landmarks();
  std::vector<double> errors;
  const std::optional<WordMap> words =
      config.match == RelocMatch::kWord ? std::optional<WordMap>(std::in_place, map, map_keyframes)
                                        : std::nullopt;
  for (const QueryRecord& q : queries.queries) {
    QueryLocalization r = words ? localize_by_words(*words, q, config)
                                : localize_query(map, map_keyframes, q, config);
    result.edges += r.edges;
    result.fits += r.fits;
    result.wrong_place_candidates += r.wrong_place_candidates;
    result.wrong_place_fits += r.wrong_place_fits;
    result.wrong_place_edges += r.wrong_place_edges;
    if (r.localized) {
      ++result.localized;
      errors.push_back(r.error_m);
      result.histogram[std::min<std::size_t>(7, static_cast<std::size_t>(r.error_m))] += 1;
    }
    result.queries.push_back(r);
  }
  if (!errors.empty()) {
    const ErrorStatistics st = compute_statistics(errors);
    result.mean_error_m = st.mean;
    result.median_error_m = st.median;
  }
  return result;
}

std::string format_relocalization_json(const RelocalizationResult& result,
                                       const RelocalizationConfig& config, const std::string& run) {
  nlohmann::ordered_json j;
  j["format"] = "fpx-reloc";
  j["version"] = 1;
  j["run"] = run;
  j["queries"] = result.queries.size();
  j["localized"] = result.localized;
  j["d_thresh_m"] = config.d_thresh_m;
  j["histogram"] = {{"bin_edges_m", {0, 1, 2, 3, 4, 5, 6, 7}}, {"counts", result.histogram}};
  j["error_m"] = {{"mean", result.mean_error_m}, {"median", result.median_error_m}};
  std::size_t keyframes_localized = 0;
  for (const auto& q : result.queries) keyframes_localized += q.edges;
  j["keyframes_localized"] = keyframes_localized;
  j["match"] = config.match == RelocMatch::kWord ? "words" : "landmark_id";
  // Against the truth (evaluation only): map keyframes retrieved for a query
  // keyframe whose word pairs are mostly other landmarks (a wrong place),
  // how many of them the thresholds rejected (RANSAC's inlier count and
  // ratio, a better fit elsewhere, d_thresh) and how many became edges.
  j["fits"] = result.fits;
  j["wrong_place_candidates"] = result.wrong_place_candidates;
  j["wrong_place_fits"] = result.wrong_place_fits;
  j["wrong_place_rejected"] = result.wrong_place_candidates - result.wrong_place_edges;
  j["wrong_place_edges"] = result.wrong_place_edges;
  j["map"] = {{"keyframes", result.map_keyframes}, {"landmarks", result.map_landmarks}};
  j["config"] = {{"min_observations", config.min_observations},
                 {"max_view_angle_deg", config.max_view_angle_rad * 180.0 / std::numbers::pi},
                 {"max_distance_ratio", config.max_distance_ratio},
                 {"min_matches", config.min_matches},
                 {"ransac_iterations", config.ransac.iterations},
                 {"inlier_threshold_m", config.ransac.inlier_threshold},
                 {"min_inliers", config.ransac.min_inliers},
                 {"min_inlier_ratio", config.ransac.min_inlier_ratio},
                 {"min_edges", config.min_edges},
                 {"alignment", to_string(config.alignment)},
                 {"seed", config.seed}};
  return j.dump(2) + "\n";
}

std::string format_relocalization_csv(const RelocalizationResult& result) {
  std::string csv = "query,localized,keyframes,edges,inliers,error_m\n";
  for (const QueryLocalization& q : result.queries) {
    char line[128];
    if (q.localized)
      std::snprintf(line, sizeof line, "%u,1,%zu,%zu,%zu,%.6f\n", q.id, q.keyframes, q.edges,
                    q.inliers, q.error_m);
    else
      std::snprintf(line, sizeof line, "%u,0,%zu,%zu,%zu,\n", q.id, q.keyframes, q.edges,
                    q.inliers);
    csv += line;
  }
  return csv;
}

}  // namespace fpx::evaluation

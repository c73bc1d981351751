#pragma once
// The re-localization metric (after chapter 5 of the seed thesis, docs/results.md):
// how well short query trajectories localize in the map a planner built.
//
// The map: the run's keyframes at their optimized poses and the landmarks
// placed from them (a landmark is the per-axis median of T_W_B p_B over the
// keyframes that measured it), each landmark remembering the viewpoints it
// was seen from. Per query keyframe: its measurements match the map's
// landmarks only where the query sees the landmark from a similar viewpoint
// (angle and distance; the stand-in for descriptor matching); with enough
// matches a RANSAC rigid fit gives the keyframe's pose in the map, an edge to
// the map keyframe sharing most inliers. Edges longer than d_thresh are
// dropped; with min_edges edges the query is localized: its odometry is
// aligned (Umeyama family) onto the edges' map positions and its error is the
// mean distance of all its aligned keyframes to ground truth.

#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "fpx/evaluation/metrics/alignment.hpp"
#include "fpx/evaluation/metrics/keyframe_records.hpp"
#include "fpx/geometry/ransac_rigid.hpp"

namespace fpx::evaluation {

/// How query measurements are paired with the map.
enum class RelocMatch : std::uint8_t {
  /// By true landmark id, where the true viewpoints are similar (the `ideal` fidelity).
  kLandmarkId,
  /// By appearance word: the map keyframes sharing the most words with the
  /// query keyframe are candidates, and their words unique in both pair
  /// measurements (word_matching.hpp), as the SLAM's loop closure does.
  kWord,
};

struct RelocalizationConfig {
  RelocMatch match = RelocMatch::kLandmarkId;
  std::size_t word_candidates = 3;  ///< kWord: map keyframes tried per query keyframe [-]
  /// Evaluation only: a retrieved map keyframe is at a wrong place when fewer
  /// than this share of its word pairs are the same true landmark [-].
  double wrong_place_pair_share = 0.5;
  /// A landmark is part of the map when this many keyframes measured it
  /// (a triangulated landmark) [-].
  std::size_t min_observations = 2;
  /// A match needs a mapped viewpoint within this angle of the query's, seen
  /// from the landmark [rad] ...
  double max_view_angle_rad = 30.0 * std::numbers::pi / 180.0;
  double max_distance_ratio = 2.0;  ///< ... and a distance within this factor [-]
  std::size_t min_matches = 10;     ///< matches needed to try a fit [-]
  geometry::RansacRigidConfig ransac{100, 0.3, 8, 0.5};  ///< the 3D-3D fit
  double d_thresh_m = 5.0;                               ///< edges longer than this are dropped [m]
  std::size_t min_edges = 3;                             ///< edges for a localized query [-]
  /// The query's odometry onto the edges' map positions: pos+yaw (roll and
  /// pitch are observable); se3 and sim3 are the alternatives.
  Alignment alignment = Alignment::posyaw;
  std::uint64_t seed = 1;  ///< RANSAC draws [-]
};

struct QueryLocalization {
  std::uint32_t id = 0;
  std::size_t keyframes = 0;               ///< [-]
  std::size_t fits = 0;                    ///< keyframes with an accepted 3D-3D fit [-]
  std::size_t edges = 0;                   ///< fits kept after the d_thresh filter [-]
  std::size_t inliers = 0;                 ///< inliers summed over the kept edges [-]
  std::size_t wrong_place_candidates = 0;  ///< retrieved map keyframes at a wrong place (truth) [-]
  std::size_t wrong_place_fits = 0;        ///< accepted fits at a wrong place (truth) [-]
  std::size_t wrong_place_edges = 0;       ///< ... of them kept after the d_thresh filter [-]
  bool localized = false;
  double error_m = 0.0;  ///< mean aligned-keyframe distance to the truth (when localized) [m]
};

struct RelocalizationResult {
  std::vector<QueryLocalization> queries;
  std::size_t localized = 0;               ///< [-]
  std::size_t map_keyframes = 0;           ///< [-]
  std::size_t map_landmarks = 0;           ///< landmarks with min_observations [-]
  std::size_t edges = 0;                   ///< kept edges over all queries [-]
  std::size_t fits = 0;                    ///< accepted 3D-3D fits over all queries [-]
  std::size_t wrong_place_candidates = 0;  ///< retrieved map keyframes at a wrong place [-]
  std::size_t wrong_place_fits = 0;        ///< accepted fits at a wrong place (truth) [-]
  std::size_t wrong_place_edges = 0;       ///< wrong-place fits kept as edges [-]
  std::array<std::size_t, 8>
      histogram{};              ///< localized queries by error: [0,1), ..., [6,7), >= 7 m
  double mean_error_m = 0.0;    ///< over localized queries (0 when none) [m]
  double median_error_m = 0.0;  ///< [m]
};

/// kWord when any measurement of `keyframes` carries a word, else kLandmarkId.
RelocMatch detect_match(const std::vector<KeyframeRecord>& keyframes);
/// The same over every keyframe of a query set.
RelocMatch detect_match(const QuerySet& queries);

/// Evaluates every query against the map of `map_keyframes`. Deterministic.
RelocalizationResult evaluate_relocalization(const std::vector<KeyframeRecord>& map_keyframes,
                                             const QuerySet& queries,
                                             const RelocalizationConfig& config);

/// reloc.json (format "fpx-reloc") and queries.csv
/// ("query,localized,keyframes,edges,inliers,error_m").
std::string format_relocalization_json(const RelocalizationResult& result,
                                       const RelocalizationConfig& config, const std::string& run);
std::string format_relocalization_csv(const RelocalizationResult& result);

}  // namespace fpx::evaluation

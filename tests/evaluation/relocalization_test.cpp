#include "fpx/evaluation/metrics/relocalization.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace fpx::evaluation {
namespace {

// A synthetic world: landmarks scattered in a 20 m x 6 m x 3 m corridor volume;
// a keyframe at a true pose measures (exactly) every landmark within 5 m in front
// of it (body x forward, 90 deg horizontal cone).
struct World {
  std::vector<Eigen::Vector3d> landmarks;
  World() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> x(0, 20), y(-3, 3), z(0, 3);
    for (int i = 0; i < 3000; ++i) landmarks.emplace_back(x(rng), y(rng), z(rng));
  }
  KeyframeRecord keyframe(std::uint32_t id, const geometry::SE3& T_W_B_true) const {
    KeyframeRecord kf;
    kf.id = id;
    kf.T_W_B_true = kf.T_W_B = kf.T_O_B = T_W_B_true;
    const geometry::SE3 T_B_W = T_W_B_true.inverse();
    for (std::uint32_t i = 0; i < landmarks.size(); ++i) {
      const Eigen::Vector3d p_B = T_B_W * landmarks[i];
      if (p_B.x() <= 0.1 || p_B.norm() > 5.0 || std::abs(std::atan2(p_B.y(), p_B.x())) > 0.78)
        continue;
      kf.measurements.push_back({i, p_B, 0.0});
    }
    return kf;
  }
};

geometry::SE3 pose(double x, double y, double yaw) {
  return geometry::SE3(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                       Eigen::Vector3d(x, y, 1.5));
}

// The map: keyframes every 0.5 m along the corridor axis looking along +x.
std::vector<KeyframeRecord> mapping_run(const World& w, const geometry::SE3& T_map_W) {
  std::vector<KeyframeRecord> map;
  for (int k = 0; k < 30; ++k) {
    KeyframeRecord kf = w.keyframe(std::uint32_t(k), pose(0.5 * k, 0.0, 0.0));
    kf.T_W_B = T_map_W * kf.T_W_B_true;  // the map's (drifted) estimate
    map.push_back(std::move(kf));
  }
  return map;
}

// A query: 6 keyframes 0.4 m apart from (x0, y0) heading `yaw`; its odometry is
// exact but in its own frame (start at the origin, yaw 0).
QueryRecord query(const World& w, std::uint32_t id, double x0, double y0, double yaw) {
  QueryRecord q;
  q.id = id;
  const geometry::SE3 T_Q_W = pose(x0, y0, yaw).inverse();
  for (int k = 0; k < 6; ++k) {
    const geometry::SE3 T = pose(x0 + 0.4 * k * std::cos(yaw), y0 + 0.4 * k * std::sin(yaw), yaw);
    KeyframeRecord kf = w.keyframe(std::uint32_t(k), T);
    kf.T_O_B = kf.T_W_B = T_Q_W * T;
    q.keyframes.push_back(std::move(kf));
  }
  return q;
}

TEST(Relocalization, AnExactMapLocalizesEveryQueryExactly) {
  const World w;
  QuerySet set;
  for (std::uint32_t i = 0; i < 5; ++i) set.queries.push_back(query(w, i, 2.0 + 2.0 * i, 0.5, 0.1));
  const auto r = evaluate_relocalization(mapping_run(w, {}), set, {});
  EXPECT_EQ(r.localized, 5u);
  for (const auto& q : r.queries) {
    EXPECT_TRUE(q.localized);
    EXPECT_EQ(q.edges, 6u);
    EXPECT_NEAR(q.error_m, 0.0, 1e-6);
  }
  EXPECT_EQ(r.histogram[0], 5u);
}

TEST(Relocalization, TheErrorIsTheMapsOffsetFromTheTruth) {
  // A map shifted 2.5 m (drift): every query localizes into it, 2.5 m from the truth.
  const World w;
  QuerySet set;
  for (std::uint32_t i = 0; i < 4; ++i)
    set.queries.push_back(query(w, i, 3.0 + 3.0 * i, -0.5, -0.1));
  const geometry::SE3 shift(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1.5, 2.0, 0.0));
  const auto r = evaluate_relocalization(mapping_run(w, shift), set, {});
  ASSERT_EQ(r.localized, 4u);
  for (const auto& q : r.queries) EXPECT_NEAR(q.error_m, 2.5, 1e-6);
  EXPECT_EQ(r.histogram[2], 4u);
  EXPECT_NEAR(r.mean_error_m, 2.5, 1e-6);
  EXPECT_NEAR(r.median_error_m, 2.5, 1e-6);
}

TEST(Relocalization, AViewFromTheOtherSideDoesNotMatch) {
  // Looking back along -x: the same landmarks, seen from the far side (> 30 deg away
  // from every mapped viewpoint): no matches, not localized.
  const World w;
  QuerySet set;
  set.queries.push_back(query(w, 0, 12.0, 0.0, M_PI));
  const auto r = evaluate_relocalization(mapping_run(w, {}), set, {});
  EXPECT_EQ(r.localized, 0u);
  EXPECT_EQ(r.queries[0].fits, 0u);
  // With a wide enough viewpoint tolerance it localizes.
  RelocalizationConfig wide;
  wide.max_view_angle_rad = M_PI;
  wide.max_distance_ratio = 100.0;
  wide.d_thresh_m = 100.0;  // the map keyframes that saw those landmarks are > 5 m behind
  EXPECT_EQ(evaluate_relocalization(mapping_run(w, {}), set, wide).localized, 1u);
}

TEST(Relocalization, EdgesLongerThanTheThresholdAreDropped) {
  // The query flies 2 m beside the mapping line: its localized keyframes lie about
  // 2 m from the map keyframes they match. d_thresh 1 m drops those edges.
  const World w;
  QuerySet set;
  set.queries.push_back(query(w, 0, 5.0, 2.0, 0.0));
  RelocalizationConfig tight;
  tight.d_thresh_m = 1.0;
  tight.max_view_angle_rad = 1.2;
  RelocalizationConfig loose = tight;
  loose.d_thresh_m = 5.0;
  const auto a = evaluate_relocalization(mapping_run(w, {}), set, tight);
  const auto b = evaluate_relocalization(mapping_run(w, {}), set, loose);
  EXPECT_GT(a.queries[0].fits, 0u);
  EXPECT_EQ(a.queries[0].edges, 0u);
  EXPECT_FALSE(a.queries[0].localized);
  EXPECT_TRUE(b.queries[0].localized);
  EXPECT_NEAR(b.queries[0].error_m, 0.0, 1e-6);
}

TEST(Relocalization, LandmarksSeenOnceAreNotInTheMap) {
  const World w;
  const std::vector<KeyframeRecord> one{w.keyframe(0, pose(5, 0, 0))};
  QuerySet set;
  set.queries.push_back(query(w, 0, 5.0, 0.0, 0.0));
  const auto r = evaluate_relocalization(one, set, {});
  EXPECT_EQ(r.map_landmarks, 0u);
  EXPECT_EQ(r.localized, 0u);
  RelocalizationConfig single;
  single.min_observations = 1;
  EXPECT_GT(evaluate_relocalization(one, set, single).map_landmarks, 100u);
}

TEST(Relocalization, CsvAndJsonHoldEveryQuery) {
  const World w;
  QuerySet set;
  set.queries.push_back(query(w, 0, 4.0, 0.0, 0.0));
  set.queries.push_back(query(w, 1, 12.0, 0.0, M_PI));
  const auto r = evaluate_relocalization(mapping_run(w, {}), set, {});
  const std::string csv = format_relocalization_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "query,localized,keyframes,edges,inliers,error_m");
  EXPECT_NE(csv.find("\n0,1,6,6,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,0,6,0,0,\n"), std::string::npos) << csv;
  const std::string json = format_relocalization_json(r, {}, "run");
  EXPECT_NE(json.find("\"localized\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"counts\": [\n      1,"), std::string::npos) << json;
}

// A corridor whose second half [10, 20) m repeats its first: landmark
// i + 1500 is landmark i moved 10 m along x, with the same appearance word.
struct RepeatedCorridor : World {
  RepeatedCorridor() {
    landmarks.resize(1500);
    for (auto& l : landmarks) l.x() *= 0.5;  // the first half, x in [0, 10)
    for (std::size_t i = 0; i < 1500; ++i)
      landmarks.push_back(landmarks[i] + Eigen::Vector3d(10.0, 0.0, 0.0));
  }
  KeyframeRecord worded(std::uint32_t id, const geometry::SE3& T) const {
    KeyframeRecord kf = keyframe(id, T);
    for (MeasurementRecord& m : kf.measurements) m.word = 1 + m.landmark_id % 1500;
    return kf;
  }
};

QueryRecord worded_query(const RepeatedCorridor& w, std::uint32_t id, double x0) {
  QueryRecord q = query(w, id, x0, 0.3, 0.05);
  for (KeyframeRecord& kf : q.keyframes)
    for (MeasurementRecord& m : kf.measurements) m.word = 1 + m.landmark_id % 1500;
  return q;
}

TEST(Relocalization, WordsRetrieveLookAlikesThatTheFitsMustOutweigh) {
  const RepeatedCorridor w;
  std::vector<KeyframeRecord> map;
  for (int k = 0; k < 30; ++k) map.push_back(w.worded(std::uint32_t(k), pose(0.5 * k, 0.0, 0.0)));
  EXPECT_EQ(detect_match(map), RelocMatch::kWord);
  RelocalizationConfig config;
  config.match = RelocMatch::kWord;
  QuerySet first, second;
  first.queries.push_back(worded_query(w, 0, 2.0));
  second.queries.push_back(worded_query(w, 0, 12.0));
  // In the first half the right place is retrieved first; its look-alike 10 m
  // on fits as well and is rejected (a better fit is kept).
  const auto a = evaluate_relocalization(map, first, config);
  ASSERT_EQ(a.localized, 1u);
  EXPECT_NEAR(a.queries[0].error_m, 0.0, 1e-6);
  EXPECT_GT(a.wrong_place_candidates, 0u);
  EXPECT_EQ(a.wrong_place_edges, 0u);
  // In the second half the look-alike comes first: perceptual aliasing puts
  // the query 10 m off, and the counts say so.
  const auto b = evaluate_relocalization(map, second, config);
  ASSERT_EQ(b.localized, 1u);
  EXPECT_GT(b.wrong_place_edges, 0u);
  EXPECT_NEAR(b.queries[0].error_m, 10.0, 0.5);
  // By true id there is no look-alike.
  config.match = RelocMatch::kLandmarkId;
  EXPECT_NEAR(evaluate_relocalization(map, second, config).queries[0].error_m, 0.0, 1e-6);
}

}  // namespace
}  // namespace fpx::evaluation

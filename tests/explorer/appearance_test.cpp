// Appearance instead of identity: words per texture class, a wallpaper that
// repeats, and look-alike places that bag-of-words retrieval proposes and
// geometric verification with the prior gate must reject.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "box_world.hpp"
#include "fpx/explorer/sim/keyframes.hpp"
#include "fpx/explorer/sim/loop_closure.hpp"

namespace fpx::explorer {
namespace {

using geometry::SE3;
using geometry::TextureClass;

// Two closed parallel corridors 12 m x 3 m x 3 m, y in [0, 3] and [12, 15]:
// corridor B is corridor A moved by 12 m = two periods of the 6 m wallpaper.
// Textured walls, sparse floor and ceiling; solid between them.
struct TwinCorridors {
  geometry::TriangleMesh mesh;
  std::vector<test::Box> solids{{{-1, 3, -1}, {13, 12, 4}}};
  TwinCorridors() {
    for (const double y0 : {0.0, 12.0})
      test::add_box_faces(mesh, {{0, y0, 0}, {12, y0 + 3, 3}}, true, TextureClass::kTextured,
                          TextureClass::kSparse);
  }
};

constexpr double kWallpaper = 3.0;  // as dense as the random texture [1/m^2]

std::vector<Landmark> worded_landmarks(const geometry::TriangleMesh& mesh) {
  std::mt19937_64 rng(4), words(5);
  std::vector<Landmark> l = sample_landmarks(mesh, {}, rng);
  AppearanceConfig a;
  a.enabled = true;
  a.wallpaper_density_per_m2 = kWallpaper;
  assign_words(l, a, words);
  add_wallpaper(mesh, a, l);
  return l;
}

Keyframe keyframe_at(std::uint32_t id, double time, const SE3& T_W_B, LandmarkObserver& observer,
                     std::mt19937_64& rng) {
  std::vector<ObservedLandmark> seen;
  observer.observe(T_W_B, rng, seen);
  KeyframeConfig kc;
  kc.outlier_probability = 0.0;
  Keyframe k;
  k.id = id;
  k.time = time;
  k.T_O_B = k.T_W_B = k.truth.T_W_B = T_W_B;
  k.measurements = measure_landmarks(seen, kc, default_camera_in_body(), rng);
  return k;
}

SE3 body(double x, double y, double yaw) {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
          Eigen::Vector3d(x, y, 1.5)};
}

TEST(Appearance, WordsComeFromTheClassVocabulariesAndTheWallpaperRepeats) {
  const TwinCorridors world;
  const std::vector<Landmark> l = worded_landmarks(world.mesh);
  const AppearanceConfig a;
  // Wallpaper features of the two north walls (y = 3 and y = 15) as
  // (x, z, word): the same sets, feature for feature, 12 m apart.
  std::set<std::tuple<long, long, std::uint32_t>> north_a, north_b;
  std::size_t wallpaper = 0;
  double textured_area = 0.0;
  for (std::size_t t = 0; t < world.mesh.triangles.size(); ++t) {
    if (world.mesh.texture[t] != TextureClass::kTextured) continue;
    const auto& tri = world.mesh.triangles[t];
    const auto& v = world.mesh.vertices;
    textured_area += 0.5 * (v[std::size_t(tri(1))] - v[std::size_t(tri(0))])
                               .cross(v[std::size_t(tri(2))] - v[std::size_t(tri(0))])
                               .norm();
  }
  for (const Landmark& lm : l) {
    ASSERT_GT(lm.word, 0u);
    if (lm.texture != TextureClass::kTextured) {
      EXPECT_GT(lm.word, 1 + a.vocabulary_textured);  // never a textured word
      continue;
    }
    if (lm.word <= a.vocabulary_textured) continue;  // a random textured word
    ++wallpaper;
    const auto key = std::make_tuple(std::lround(lm.position.x() * 1000),
                                     std::lround(lm.position.z() * 1000), lm.word);
    if (std::abs(lm.position.y() - 3.0) < 1e-9) north_a.insert(key);
    if (std::abs(lm.position.y() - 15.0) < 1e-9) north_b.insert(key);
  }
  EXPECT_GT(north_a.size(), 10u);
  EXPECT_EQ(north_a, north_b);
  // kWallpaper features per m^2 in expectation over the cells of the pattern.
  EXPECT_NEAR(double(wallpaper) / textured_area, kWallpaper, 0.5);
}

TEST(Appearance, LookAlikeCorridorsAreProposedAndThePriorGateRejectsThem) {
  const TwinCorridors world;
  const LandmarkGrid grid(worded_landmarks(world.mesh));
  const test::BoxLineOfSight los(world.solids);
  ObservationConfig oc;
  oc.view_bin_rad = 40.0 * std::numbers::pi / 180.0;
  LandmarkObserver observer(oc, grid, los);
  std::mt19937_64 rng(7);
  // A early, B (the look-alike) later, both in the middle of their corridor,
  // 2.5 m from its north wall and facing it.
  const double north = std::numbers::pi / 2;
  const Keyframe a = keyframe_at(0, 0.0, body(6.0, 0.5, north), observer, rng);
  const Keyframe b = keyframe_at(30, 60.0, body(6.0, 12.5, north), observer, rng);
  std::vector<Keyframe> keyframes(31);
  keyframes[0] = a;
  keyframes[30] = b;
  for (std::uint32_t k = 1; k < 30; ++k) keyframes[k].id = k, keyframes[k].time = 2.0 * k;

  LoopClosureConfig lc;
  // True ids: nothing in common, no candidate.
  LoopCandidateIndex by_id(LoopMatch::kLandmarkId);
  by_id.add(a);
  EXPECT_FALSE(by_id.best_candidate(b, keyframes, lc));

  // Words: the wallpaper makes A a candidate for B ...
  lc.match = LoopMatch::kWord;
  LoopCandidateIndex by_word(LoopMatch::kWord);
  by_word.add(a);
  const auto candidate = by_word.best_candidate(b, keyframes, lc);
  ASSERT_TRUE(candidate);
  EXPECT_EQ(*candidate, 0u);
  // ... its word matches agree on one rigid motion: "the same place" ...
  Eigen::Matrix3Xd p_a, p_b;
  shared_measurements(a, b, p_a, p_b, LoopMatch::kWord);
  EXPECT_GE(p_a.cols(), 10);
  std::mt19937_64 ransac_rng(3);
  const geometry::RigidFit fit = geometry::ransac_rigid(p_a, p_b, lc.ransac, ransac_rng);
  ASSERT_TRUE(fit.ok);
  EXPECT_LT(fit.T_a_b.translation.norm(), 0.3);
  // ... while the truth is 12 m apart (along A's body x, which points north): a false closure,
  // which the prior gate rejects for an agent that knows where it is to a metre or two ...
  const SE3 predicted = a.T_W_B.inverse() * b.T_W_B;
  EXPECT_NEAR((predicted.translation - Eigen::Vector3d(12.0, 0, 0)).norm(), 0.0, 1e-9);
  lc.gate_sigmas = 3.0;
  EXPECT_FALSE(passes_prior_gate(predicted, fit.T_a_b, 1.0 * 1.0, lc));
  // ... and lets through for one that believes it may have drifted 4 m
  // (3 sigma + 1 m = 13 m > 12 m).
  EXPECT_TRUE(passes_prior_gate(predicted, fit.T_a_b, 4.0 * 4.0, lc));

  // A true revisit of A: it ranks A above the look-alike B, and its fit is
  // the true one and passes the gate.
  const Keyframe c = keyframe_at(60, 120.0, body(6.3, 0.6, north + 0.1), observer, rng);
  keyframes.resize(61);
  for (std::uint32_t k = 31; k < 60; ++k) keyframes[k].id = k, keyframes[k].time = 60.0 + 2.0 * k;
  keyframes[60] = c;
  by_word.add(b);
  const auto revisit = by_word.best_candidate(c, keyframes, lc);
  ASSERT_TRUE(revisit);
  EXPECT_EQ(*revisit, 0u);
  shared_measurements(a, c, p_a, p_b, LoopMatch::kWord);
  const geometry::RigidFit fit_c = geometry::ransac_rigid(p_a, p_b, lc.ransac, ransac_rng);
  ASSERT_TRUE(fit_c.ok);
  const SE3 truth_c = a.truth.T_W_B.inverse() * c.truth.T_W_B;
  EXPECT_LT((fit_c.T_a_b.translation - truth_c.translation).norm(), 0.15);
  EXPECT_TRUE(passes_prior_gate(truth_c, fit_c.T_a_b, 1.0, lc));
}

TEST(Appearance, ViewpointChangesTheWordSeen) {
  Landmark lm;
  lm.word = 17;
  lm.normal = Eigen::Vector3d::UnitX();
  lm.position = Eigen::Vector3d::Zero();
  // Head-on and 20 deg off: one 40 deg bin ([0, 40) deg from -90 deg); 60 deg off: another.
  const double head_on = viewing_angle(lm, {2, 0, 0});
  const double off20 = viewing_angle(lm, {2 * std::cos(0.35), 2 * std::sin(0.35), 0});
  EXPECT_NEAR(head_on, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(off20), 0.35, 1e-12);
  EXPECT_EQ(observed_word(17, -1), 17u);
  EXPECT_NE(observed_word(17, 2), observed_word(17, 3));
  EXPECT_EQ(observed_word(17, 2), observed_word(17, 2));
}

}  // namespace
}  // namespace fpx::explorer

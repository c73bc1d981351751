#include "fpx/explorer/sim/run_log.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/trajectory_io.hpp"

namespace fpx::explorer {

namespace {

using Json = nlohmann::ordered_json;

// A pose as {"t": [x, y, z], "q": [qx, qy, qz, qw]} (TUM's quaternion order).
Json pose_json(const geometry::SE3& T) {
  const auto& q = T.rotation;
  return Json{{"t", {T.translation.x(), T.translation.y(), T.translation.z()}},
              {"q", {q.x(), q.y(), q.z(), q.w()}}};
}

const char* kind_name(OdometryEvent::Kind kind) {
  switch (kind) {
    case OdometryEvent::Kind::kLoopClosure:
      return "loop_closure";
    case OdometryEvent::Kind::kDivergence:
      return "divergence";
    case OdometryEvent::Kind::kDivergenceDetected:
      return "divergence_detected";
  }
  return "unknown";
}

Json keyframes_json(const std::vector<Keyframe>& keyframes) {
  Json list = Json::array();
  for (const Keyframe& k : keyframes) {
    Json measurements = Json::array();
    for (const LandmarkMeasurement& m : k.measurements)
      measurements.push_back({m.landmark_id, m.p_B.x(), m.p_B.y(), m.p_B.z(), m.sigma, m.word});
    list.push_back(Json{{"id", k.id},
                        {"tick", k.tick},
                        {"time", k.time},
                        {"T_O_B", pose_json(k.T_O_B)},
                        {"T_W_B", pose_json(k.T_W_B)},
                        {"measurements", std::move(measurements)},
                        {"truth", {{"T_W_B", pose_json(k.truth.T_W_B)}}}});
  }
  return list;
}

const Json kMeasurementFields = {"landmark_id", "x_B", "y_B", "z_B", "sigma", "word"};

}  // namespace

std::string format_keyframes_json(const std::vector<Keyframe>& keyframes) {
  Json doc{{"format", "fpx-keyframes"},
           {"version", 1},
           {"measurement_fields", kMeasurementFields},
           {"keyframes", keyframes_json(keyframes)}};
  return doc.dump(1) + "\n";
}

std::string format_queries_json(const std::vector<QueryTrajectory>& queries,
                                const std::string& environment, std::uint64_t world_seed,
                                std::uint64_t seed, const QueryConfig& config) {
  Json list = Json::array();
  for (const QueryTrajectory& q : queries)
    list.push_back(Json{{"id", q.id}, {"keyframes", keyframes_json(q.keyframes)}});
  constexpr double kDeg = 180.0 / std::numbers::pi;
  Json doc{{"format", "fpx-queries"},
           {"version", 1},
           {"environment", environment},
           {"world_seed", world_seed},
           {"seed", seed},
           {"config",
            {{"count", config.count},
             {"length_m", config.length_m},
             {"duration_s", config.duration_s},
             {"clearance_m", config.clearance_m},
             {"min_height_m", config.min_height_m},
             {"max_height_m", config.max_height_m},
             {"max_climb_m", config.max_climb_m},
             {"max_heading_offset_deg", config.max_heading_offset_rad * kDeg},
             {"max_turn_deg", config.max_turn_rad * kDeg},
             {"keyframe_spacing_m", config.keyframe_spacing_m},
             {"keyframe_rotation_deg", config.keyframe_rotation_rad * kDeg}}},
           {"measurement_fields", kMeasurementFields},
           {"frames",
            "T_O_B = T_W_B: the query's odometry relative to its first keyframe; "
            "truth.T_W_B: ground truth, for the evaluator only"},
           {"queries", std::move(list)}};
  return doc.dump(1) + "\n";
}

std::string format_events_jsonl(const std::vector<OdometryEvent>& odometry,
                                const std::vector<CollisionEvent>& collisions) {
  std::vector<std::pair<std::int64_t, Json>> events;
  for (const OdometryEvent& e : odometry) {
    Json j{
        {"kind", kind_name(e.kind)}, {"tick", e.tick}, {"time", e.time}, {"keyframe", e.keyframe}};
    if (e.kind == OdometryEvent::Kind::kLoopClosure) {
      j["matched_keyframe"] = e.matched_keyframe;
      j["shared_landmarks"] = e.shared_landmarks;
      j["inliers"] = e.inliers;
      j["correction_m"] = e.correction_translation;
      j["correction_yaw_rad"] = e.correction_yaw;
      j["false_match"] = e.false_match;  // against the truth: evaluation only
    }
    events.emplace_back(e.tick, std::move(j));
  }
  for (const CollisionEvent& c : collisions)
    events.emplace_back(c.tick, Json{{"kind", "collision"},
                                     {"tick", c.tick},
                                     {"time", c.time},
                                     {"position", {c.position.x(), c.position.y(), c.position.z()}},
                                     {"duration_s", c.duration_s}});
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out;
  for (const auto& [tick, j] : events) out += j.dump() + "\n";
  return out;
}

void write_run_logs(const std::string& dir, const SimulationResult& result) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path d(dir);
  geometry::write_tum((d / "gt.tum").string(), result.ground_truth);
  geometry::write_tum((d / "est.tum").string(), result.estimate);
  geometry::write_tum((d / "odom.tum").string(), result.odometry);
  geometry::write_file_atomically((d / "keyframes.json").string(),
                                  format_keyframes_json(result.keyframes));
  geometry::write_file_atomically((d / "events.jsonl").string(),
                                  format_events_jsonl(result.odometry_events, result.collisions));
  std::string tracking = "t,tracked_landmarks,position_error_m\n";
  for (std::size_t i = 0; i < result.tracked.size(); ++i) {
    char line[96];
    const double error =
        (result.ground_truth.poses[i].translation - result.estimate.poses[i].translation).norm();
    std::snprintf(line, sizeof line, "%.3f,%u,%.6f\n", result.ground_truth.stamps[i],
                  unsigned{result.tracked[i]}, error);
    tracking += line;
  }
  geometry::write_file_atomically((d / "tracking.csv").string(), tracking);
  result.map->write_binary((d / "map.bt").string());
}

}  // namespace fpx::explorer

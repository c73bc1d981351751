#include "fpx/evaluation/metrics/keyframe_records.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {
namespace {

using Json = nlohmann::json;

Json load(const std::string& path, const char* format) {
  std::ifstream in(path);
  if (!in) throw geometry::InputError(path, "cannot open the file");
  Json doc;
  try {
    doc = Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw geometry::InputError(path, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", std::string()) != format)
    throw geometry::InputError(path, std::string("not an ") + format + " file (\"format\" key)");
  return doc;
}

geometry::SE3 pose(const Json& j) {
  const auto& t = j.at("t");
  const auto& q = j.at("q");
  const Eigen::Quaterniond quat(q.at(3).get<double>(), q.at(0).get<double>(), q.at(1).get<double>(),
                                q.at(2).get<double>());
  if (!(quat.norm() > 0.0)) throw std::invalid_argument("quaternion of zero norm");
  return geometry::SE3(
      quat.normalized(),
      Eigen::Vector3d(t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()));
}

std::vector<KeyframeRecord> keyframes(const Json& list, const std::string& path,
                                      const std::string& where) {
  std::vector<KeyframeRecord> out;
  out.reserve(list.size());
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Json& j = list[k];
    try {
      KeyframeRecord r;
      r.id = j.at("id").get<std::uint32_t>();
      r.time = j.at("time").get<double>();
      r.T_O_B = pose(j.at("T_O_B"));
      r.T_W_B = pose(j.at("T_W_B"));
      r.T_W_B_true = pose(j.at("truth").at("T_W_B"));
      for (const Json& m : j.at("measurements")) {
        MeasurementRecord mr;
        mr.landmark_id = m.at(0).get<std::uint32_t>();
        mr.p_B =
            Eigen::Vector3d(m.at(1).get<double>(), m.at(2).get<double>(), m.at(3).get<double>());
        mr.sigma = m.at(4).get<double>();
        if (m.size() > 5) mr.word = m.at(5).get<std::uint32_t>();
        if (!mr.p_B.allFinite()) throw std::invalid_argument("non-finite measurement");
        r.measurements.push_back(mr);
      }
      std::sort(r.measurements.begin(), r.measurements.end(),
                [](const MeasurementRecord& a, const MeasurementRecord& b) {
                  return a.landmark_id < b.landmark_id;
                });
      out.push_back(std::move(r));
    } catch (const std::exception& e) {
      throw geometry::InputError(path, where + "keyframe " + std::to_string(k) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

std::vector<KeyframeRecord> read_keyframes_json(const std::string& path) {
  const Json doc = load(path, "fpx-keyframes");
  if (!doc.contains("keyframes") || !doc["keyframes"].is_array())
    throw geometry::InputError(path, "no \"keyframes\" array");
  return keyframes(doc["keyframes"], path, "");
}

QuerySet read_queries_json(const std::string& path) {
  const Json doc = load(path, "fpx-queries");
  if (!doc.contains("queries") || !doc["queries"].is_array())
    throw geometry::InputError(path, "no \"queries\" array");
  QuerySet set;
  try {
    set.environment = doc.at("environment").get<std::string>();
    set.world_seed = doc.at("world_seed").get<std::uint64_t>();
    set.seed = doc.at("seed").get<std::uint64_t>();
  } catch (const std::exception& e) {
    throw geometry::InputError(path, e.what());
  }
  for (std::size_t k = 0; k < doc["queries"].size(); ++k) {
    const Json& q = doc["queries"][k];
    if (!q.is_object() || !q.contains("keyframes") || !q["keyframes"].is_array())
      throw geometry::InputError(path, "query " + std::to_string(k) + ": no keyframes");
    QueryRecord r;
    r.id = q.value("id", static_cast<std::uint32_t>(k));
    r.keyframes = keyframes(q["keyframes"], path, "query " + std::to_string(k) + ", ");
    set.queries.push_back(std::move(r));
  }
  return set;
}

}  // namespace fpx::evaluation

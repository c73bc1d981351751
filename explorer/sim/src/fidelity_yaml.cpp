// The fidelity YAML adapter: a profile name, or a file that starts from a
// profile and overrides keys (the same keys fidelity_json writes).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>

#include "fpx/explorer/sim/fidelity.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::explorer {

namespace {

using geometry::InputError;
constexpr double kDeg = std::numbers::pi / 180.0;
using Parser = std::function<void(const YAML::Node&)>;

std::string key_list(const std::map<std::string, Parser>& fields) {
  std::string list;
  for (const auto& [name, parse] : fields) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// Every key of one section with its parser; unknown keys list the valid ones.
class Section {
 public:
  Section(std::string file, std::string name) : file_(std::move(file)), name_(std::move(name)) {}

  void number(const std::string& key, double& out, double scale = 1.0) {
    fields_[key] = [this, key, &out, scale](const YAML::Node& n) {
      double v = 0.0;
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        fail("'" + key + "' is not a number");
      }
      if (!std::isfinite(v)) fail("'" + key + "' is not finite");
      out = v * scale;
    };
  }
  /// A whole number in [0, max].
  template <typename Count>
  void count(const std::string& key, Count& out, long long max) {
    fields_[key] = [this, key, &out, max](const YAML::Node& n) {
      long long v = 0;
      try {
        v = n.as<long long>();
      } catch (const YAML::Exception&) {
        fail("'" + key + "' is not a whole number");
      }
      if (v < 0 || v > max) fail("'" + key + "' must be in [0, " + std::to_string(max) + "]");
      out = static_cast<Count>(v);
    };
  }
  template <typename Enum>
  void choice(const std::string& key, Enum& out, std::map<std::string, Enum> names) {
    fields_[key] = [this, key, &out, names](const YAML::Node& n) {
      const std::string v = n.IsScalar() ? n.as<std::string>() : "";
      const auto it = names.find(v);
      if (it == names.end()) {
        std::string list;
        for (const auto& [name, e] : names) list += (list.empty() ? "" : ", ") + name;
        fail("'" + key + "': unknown value '" + v + "' (valid: " + list + ")");
      }
      out = it->second;
    };
  }
  void parse(const YAML::Node& node) const {
    if (!node.IsMap()) fail("must be a mapping");
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) fail("a key is not a plain name");
      const std::string key = kv.first.as<std::string>();
      const auto it = fields_.find(key);
      if (it == fields_.end()) fail("unknown key '" + key + "' (valid: " + key_list(fields_) + ")");
      it->second(kv.second);
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, (name_.empty() ? "" : name_ + ": ") + what);
  }

 private:
  std::string file_, name_;
  std::map<std::string, Parser> fields_;
};

std::optional<FidelityProfile> profile_named(const std::string& name) {
  for (const FidelityProfile p :
       {FidelityProfile::kIdeal, FidelityProfile::kRealistic, FidelityProfile::kHarsh})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

void read_sections(const std::string& path, const YAML::Node& doc, FidelityConfig& f) {
  Section depth(path, "depth");
  depth.number("sigma_0_m", f.depth.sigma_0_m);
  depth.number("sigma_per_m2", f.depth.sigma_per_m2);
  depth.number("sigma_z0_m", f.depth.sigma_z0_m);
  depth.number("sigma_angle_m", f.depth.sigma_angle_m);
  depth.number("dropout_angle_start_deg", f.depth.dropout_angle_start_rad, kDeg);
  depth.number("dropout_angle_full_deg", f.depth.dropout_angle_full_rad, kDeg);
  depth.number("dropout_range_start_m", f.depth.dropout_range_start_m);

  Section landmarks(path, "landmarks");
  landmarks.choice(
      "noise", f.landmarks.noise,
      {{"isotropic", MeasurementNoise::kIsotropic}, {"stereo", MeasurementNoise::kStereo}});
  landmarks.number("focal_px", f.landmarks.stereo.focal_px);
  landmarks.number("baseline_m", f.landmarks.stereo.baseline_m);
  landmarks.number("disparity_sigma_px", f.landmarks.stereo.disparity_sigma_px);
  landmarks.number("pixel_sigma_px", f.landmarks.stereo.pixel_sigma_px);

  Section matching(path, "matching");
  matching.choice("match", f.matching.match,
                  {{"landmark_id", LoopMatch::kLandmarkId}, {"words", LoopMatch::kWord}});
  AppearanceConfig& a = f.matching.appearance;
  matching.count("vocabulary_textured", a.vocabulary_textured, 100000000);
  matching.count("vocabulary_sparse", a.vocabulary_sparse, 100000000);
  matching.number("wallpaper_density_per_m2", a.wallpaper_density_per_m2);
  matching.number("pattern_period_m", a.pattern_period_m);
  matching.number("pattern_cell_m", a.pattern_cell_m);
  matching.number("view_bin_deg", f.matching.view_bin_rad, kDeg);
  matching.number("gate_sigmas", f.matching.gate_sigmas);
  matching.number("gate_min_m", f.matching.gate_min_m);

  Section drift(path, "drift");
  const double per_h = kDeg / 3600.0;  // deg/h -> rad/s
  drift.number("gyro_bias_deg_per_h", f.drift.gyro_bias_sigma_rad_per_s, per_h);
  drift.number("gyro_bias_walk_deg_per_h_sqrt_s", f.drift.gyro_bias_walk_rad_per_s_sqrt_s, per_h);
  drift.number("scale_error_sigma", f.drift.scale_error_sigma);
  drift.number("believed_noise_share", f.drift.believed_noise_share);
  drift.number("white_noise_scale", f.drift.white_noise_scale);
  drift.number("vertical_noise_scale", f.drift.vertical_noise_scale);

  Section divergence(path, "divergence");
  divergence.choice(
      "detector", f.divergence.detector,
      {{"truth", DivergenceDetector::kTruth}, {"observed", DivergenceDetector::kObserved}});
  divergence.number("spurious_tracks_mean", f.divergence.spurious_tracks_mean);
  divergence.count("observed_min_tracked", f.divergence.observed_min_tracked, 100000);
  divergence.number("observed_min_duration_s", f.divergence.observed_min_duration_s);
  divergence.number("innovation_alarm_m", f.divergence.innovation_alarm_m);

  Section top(path, "");
  top.choice("world", f.world,
             {{"plan", TrueWorld::kPlan}, {"environment", TrueWorld::kEnvironment}});
  std::map<std::string, const Section*> sections{{"depth", &depth},
                                                 {"landmarks", &landmarks},
                                                 {"matching", &matching},
                                                 {"drift", &drift},
                                                 {"divergence", &divergence}};
  for (const auto& kv : doc) {
    if (!kv.first.IsScalar()) throw InputError(path, "a key is not a plain name");
    const std::string key = kv.first.as<std::string>();
    if (key == "profile") continue;
    if (key == "world") {
      YAML::Node one;
      one["world"] = kv.second;
      top.parse(one);
      continue;
    }
    const auto it = sections.find(key);
    if (it == sections.end())
      throw InputError(path, "unknown key '" + key +
                                 "' (valid: depth, divergence, drift, landmarks, matching, "
                                 "profile, world)");
    it->second->parse(kv.second);
  }
}

}  // namespace

FidelityConfig read_fidelity(const std::string& name_or_file) {
  if (const auto p = profile_named(name_or_file)) return fidelity_profile(*p);
  if (!geometry::is_file(name_or_file))
    throw InputError(name_or_file,
                     "not a fidelity profile (ideal, realistic, harsh) nor a readable YAML file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(name_or_file);
  } catch (const YAML::Exception& e) {
    throw InputError(name_or_file, "malformed YAML: " + e.msg + " (line " +
                                       std::to_string(e.mark.line + 1) + ")");
  }
  if (!doc.IsMap()) throw InputError(name_or_file, "a fidelity file is a YAML mapping");
  FidelityProfile base = default_profile();
  if (const YAML::Node p = doc["profile"]) {
    const std::string name = p.IsScalar() ? p.as<std::string>() : "";
    const auto named = profile_named(name);
    if (!named)
      throw InputError(name_or_file,
                       "'profile': unknown value '" + name + "' (valid: harsh, ideal, realistic)");
    base = *named;
  }
  FidelityConfig f = fidelity_profile(base);
  f.source = name_or_file;
  read_sections(name_or_file, doc, f);
  try {
    f.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(name_or_file, e.what());
  }
  return f;
}

}  // namespace fpx::explorer

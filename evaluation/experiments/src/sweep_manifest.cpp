#include "fpx/evaluation/experiments/sweep_manifest.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {

namespace {

using geometry::InputError;
using nlohmann::ordered_json;

template <typename T>
std::string listed(const std::vector<T>& items) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < items.size(); ++i) s << (i ? " " : "") << items[i];
  s << ']';
  return s.str();
}

std::string listed(const std::map<std::string, double>& durations) {
  std::ostringstream s;
  s << '[';
  for (auto it = durations.begin(); it != durations.end(); ++it)
    s << (it == durations.begin() ? "" : " ") << it->first << '=' << it->second << 's';
  s << ']';
  return s.str();
}

template <typename T>
std::string differ(const char* what, const T& wanted, const T& existing) {
  if (wanted == existing) return {};
  return std::string(what) + " are " + listed(wanted) + " here but " + listed(existing) +
         " in the manifest";
}

std::string differ_value(const char* what, const auto& wanted, const auto& existing) {
  if (wanted == existing) return {};
  std::ostringstream s;
  s << std::boolalpha << what << " is " << wanted << " here but " << existing << " in the manifest";
  return s.str();
}

// A JSON whole number >= 0 (nlohmann's get<std::uint64_t>() of a float like 1e20 is UB).
std::uint64_t whole_number(const nlohmann::json& value, const std::string& file,
                           const std::string& what) {
  if (!value.is_number_unsigned()) throw InputError(file, "'" + what + "' is not a whole number");
  return value.get<std::uint64_t>();
}

}  // namespace

SweepManifest make_manifest(const SweepGrid& grid) { return {grid, expand_grid(grid)}; }

std::string manifest_json(const SweepManifest& m) {
  ordered_json j;
  j["format"] = "fpx-sweep";
  j["version"] = 1;
  j["envs"] = m.grid.envs;
  j["planners"] = m.grid.planners;
  j["seeds"] = m.grid.seeds;
  j["durations_s"] = ordered_json::object();
  for (const auto& [env, s] : m.grid.durations_s) j["durations_s"][env] = s;
  j["queries"] = {{"n", m.grid.queries_n}, {"seed", m.grid.queries_seed}};
  j["d_thresh_m"] = m.grid.d_thresh_m;
  j["reloc"] = m.grid.reloc;
  j["fidelity"] = m.grid.fidelity;
  // Written only when set: manifests of sweeps without it stay as they were.
  if (m.grid.map_reintegration) j["map_reintegration"] = true;
  j["runs"] = ordered_json::array();
  for (const SweepRun& r : m.runs)
    j["runs"].push_back({{"env", r.env}, {"planner", r.planner}, {"seed", r.seed}, {"dir", r.dir}});
  return j.dump(2) + "\n";
}

SweepManifest parse_manifest(const std::string& text, const std::string& file) {
  SweepManifest m;
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.at("format") != "fpx-sweep") throw InputError(file, "is not an fpx-sweep manifest");
    if (j.at("version") != 1)
      throw InputError(file, "has manifest version " + j.at("version").dump() + " (known: 1)");
    SweepGrid& g = m.grid;
    g.envs = j.at("envs").get<std::vector<std::string>>();
    g.planners = j.at("planners").get<std::vector<std::string>>();
    if (!j.at("seeds").is_array()) throw InputError(file, "'seeds' is not an array");
    for (const auto& seed : j.at("seeds")) g.seeds.push_back(whole_number(seed, file, "seeds"));
    g.durations_s = j.at("durations_s").get<std::map<std::string, double>>();
    g.queries_n = whole_number(j.at("queries").at("n"), file, "queries.n");
    g.queries_seed = whole_number(j.at("queries").at("seed"), file, "queries.seed");
    g.d_thresh_m = j.at("d_thresh_m").get<double>();
    g.reloc = j.at("reloc").get<bool>();
    // Manifests from before fidelity profiles were simulated as `ideal` is now.
    g.fidelity = j.value("fidelity", std::string("ideal"));
    if (j.contains("map_reintegration") && !j.at("map_reintegration").is_boolean())
      throw InputError(file, "'map_reintegration' must be true or false");
    g.map_reintegration = j.value("map_reintegration", false);
    for (const auto& r : j.at("runs"))
      m.runs.push_back({r.at("env").get<std::string>(), r.at("planner").get<std::string>(),
                        whole_number(r.at("seed"), file, "runs.seed"),
                        r.at("dir").get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("is not a valid sweep manifest: ") + e.what());
  }
  const auto expected = expand_grid(m.grid);
  bool same = expected.size() == m.runs.size();
  for (std::size_t i = 0; same && i < expected.size(); ++i)
    same = expected[i].env == m.runs[i].env && expected[i].planner == m.runs[i].planner &&
           expected[i].seed == m.runs[i].seed && expected[i].dir == m.runs[i].dir;
  if (!same) throw InputError(file, "'runs' is not the grid of envs x planners x seeds");
  for (const auto& env : m.grid.envs)
    if (!m.grid.durations_s.count(env))
      throw InputError(file, "has no duration for environment '" + env + "'");
  return m;
}

SweepManifest read_manifest(const std::filesystem::path& sweep_dir) {
  const auto path = sweep_dir / "manifest.json";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be read (not a sweep directory?)");
  std::stringstream s;
  s << in.rdbuf();
  return parse_manifest(s.str(), path.string());
}

std::string manifest_difference(const SweepManifest& wanted, const SweepManifest& existing) {
  const SweepGrid &a = wanted.grid, &b = existing.grid;
  for (std::string d :
       {differ("environments", a.envs, b.envs), differ("planners", a.planners, b.planners),
        differ("seeds", a.seeds, b.seeds), differ("durations", a.durations_s, b.durations_s),
        differ_value("reloc", a.reloc, b.reloc), differ_value("--fidelity", a.fidelity, b.fidelity),
        differ_value("--map-reintegration", a.map_reintegration, b.map_reintegration),
        differ_value("--queries-n", a.queries_n, b.queries_n),
        differ_value("--queries-seed", a.queries_seed, b.queries_seed),
        differ_value("--d-thresh", a.d_thresh_m, b.d_thresh_m)})
    if (!d.empty()) return d;
  return {};
}

void establish_manifest(const std::filesystem::path& sweep_dir, const SweepManifest& manifest) {
  namespace fs = std::filesystem;
  const fs::path path = sweep_dir / "manifest.json";
  if (fs::exists(path)) {
    const std::string difference = manifest_difference(manifest, read_manifest(sweep_dir));
    if (!difference.empty())
      throw InputError(path.string(), "belongs to another sweep: " + difference +
                                          " (use a new -o DIR, or the manifest's arguments)");
    return;
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sweep_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != ".lock" && name != ".locks" && name.rfind("manifest.json.tmp.", 0) != 0)
      throw InputError(sweep_dir.string(),
                       "is not empty and has no manifest.json (not a sweep directory)");
  }
  geometry::write_file_atomically(path.string(), manifest_json(manifest));
}

}  // namespace fpx::evaluation

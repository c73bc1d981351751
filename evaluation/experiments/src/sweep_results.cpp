#include "fpx/evaluation/experiments/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/json_fields.hpp"

namespace fpx::evaluation {

using geometry::InputError;
using geometry::json_count;
using geometry::json_member;
using geometry::json_number;
using geometry::json_text;
using nlohmann::json;
namespace fs = std::filesystem;

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kComplete:
      return "complete";
    case RunStatus::kIncomplete:
      return "incomplete";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kMissing:
      return "missing";
  }
  return "?";
}

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, sep)) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

double parse_cell(const std::string& cell, const std::string& file, std::size_t line,
                  const std::string& column) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(v))
    throw InputError(file, "line " + std::to_string(line) + ": " + column + " '" + cell +
                               "' is not a finite number");
  return v;
}

/// The rows of a CSV with a header, as text cells; checks the column count.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line_numbers;
  int column(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return static_cast<int>(k);
    return -1;
  }
};

Csv parse_csv(const std::string& content, const std::string& file) {
  Csv csv;
  std::istringstream in(content);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (csv.header.empty()) {
      csv.header = split(line, ',');
      continue;
    }
    auto cells = split(line, ',');
    if (cells.size() != csv.header.size())
      throw InputError(file, "line " + std::to_string(number) + ": " +
                                 std::to_string(cells.size()) + " columns, the header has " +
                                 std::to_string(csv.header.size()));
    csv.rows.push_back(std::move(cells));
    csv.line_numbers.push_back(number);
  }
  if (csv.header.empty()) throw InputError(file, "empty file (no header)");
  return csv;
}

}  // namespace

RunAte parse_ate_json(const std::string& content, const std::string& file) {
  const json j = geometry::parse_json_object(content, file);
  RunAte a;
  a.pairs = json_count(j, "pairs", file);
  a.translation_rmse_m =
      json_number(json_member(j, "translation", file), "rmse", file, "translation.");
  a.rotation_rmse_deg =
      json_number(json_member(j, "rotation_deg", file), "rmse", file, "rotation_deg.");
  return a;
}

CoverageSeries parse_coverage_csv(const std::string& content, const std::string& file) {
  const Csv csv = parse_csv(content, file);
  const int t = csv.column("t_s"), free = csv.column("free_area_fraction"),
            wall = csv.column("wall_length_fraction");
  if (t < 0 || free < 0)
    throw InputError(file, "header must have t_s and free_area_fraction columns");
  CoverageSeries s;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    const std::size_t line = csv.line_numbers[r];
    const double ts = parse_cell(row[t], file, line, "t_s");
    if (!s.t_s.empty() && ts <= s.t_s.back())
      throw InputError(file, "line " + std::to_string(line) + ": t_s must increase");
    s.t_s.push_back(ts);
    s.free_area_fraction.push_back(parse_cell(row[free], file, line, "free_area_fraction"));
    if (wall >= 0)
      s.wall_length_fraction.push_back(parse_cell(row[wall], file, line, "wall_length_fraction"));
  }
  return s;
}

RunReloc parse_reloc_json(const std::string& content, const std::string& file) {
  const json j = geometry::parse_json_object(content, file);
  if (json_text(j, "format", file) != "fpx-reloc")
    throw InputError(file, "format is not fpx-reloc");
  RunReloc r;
  r.queries = json_count(j, "queries", file);
  r.localized = json_count(j, "localized", file);
  if (r.localized > r.queries) throw InputError(file, "more queries localized than queries");
  if (j.contains("d_thresh_m")) r.d_thresh_m = json_number(j, "d_thresh_m", file);
  const json& h = json_member(j, "histogram", file);
  const json& edges = json_member(h, "bin_edges_m", file, "histogram.");
  const json& counts = json_member(h, "counts", file, "histogram.");
  if (!edges.is_array() || !counts.is_array() || edges.empty())
    throw InputError(file, "histogram.bin_edges_m and histogram.counts must be arrays");
  if (edges.size() != counts.size())
    throw InputError(file, "histogram has " + std::to_string(counts.size()) + " counts for " +
                               std::to_string(edges.size()) +
                               " bin edges (one count per edge, the last bin is open)");
  double total = 0.0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!edges[k].is_number() || !counts[k].is_number() || counts[k].get<double>() < 0)
      throw InputError(file, "histogram entries must be numbers, counts >= 0");
    r.bin_edges_m.push_back(edges[k].get<double>());
    r.counts.push_back(counts[k].get<double>());
    total += r.counts.back();
    if (k > 0 && r.bin_edges_m[k] <= r.bin_edges_m[k - 1])
      throw InputError(file, "histogram.bin_edges_m must increase");
  }
  if (std::fabs(total - static_cast<double>(r.localized)) > 0.5)
    throw InputError(file, "histogram counts sum to " + std::to_string(total) + ", not localized " +
                               std::to_string(r.localized));
  if (j.contains("error_m") && j.at("error_m").is_object()) {
    const json& e = j.at("error_m");
    if (e.contains("mean") && e.at("mean").is_number()) r.error_mean_m = e.at("mean").get<double>();
    if (e.contains("median") && e.at("median").is_number())
      r.error_median_m = e.at("median").get<double>();
  }
  return r;
}

std::vector<double> parse_queries_csv(const std::string& content, const std::string& file) {
  const Csv csv = parse_csv(content, file);
  const int q = csv.column("query"), e = csv.column("edges");
  if (q < 0 || e < 0) throw InputError(file, "header must have query and edges columns");
  std::vector<double> edges(csv.rows.size(), -1.0);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::size_t line = csv.line_numbers[r];
    const double id = parse_cell(csv.rows[r][q], file, line, "query");
    if (id < 0 || id != std::floor(id) || id >= static_cast<double>(edges.size()))
      throw InputError(file, "line " + std::to_string(line) + ": query id must be 0.." +
                                 std::to_string(edges.size() - 1));
    auto& slot = edges[static_cast<std::size_t>(id)];
    if (slot >= 0) throw InputError(file, "line " + std::to_string(line) + ": repeated query id");
    slot = parse_cell(csv.rows[r][e], file, line, "edges");
    if (slot < 0) throw InputError(file, "line " + std::to_string(line) + ": edges must be >= 0");
  }
  return edges;
}

namespace {

RunResult read_run(const fs::path& sweep, const json& entry, const std::string& manifest) {
  RunResult r;
  r.env = json_text(entry, "env", manifest);
  r.planner = json_text(entry, "planner", manifest);
  const json& seed = json_member(entry, "seed", manifest);
  if (!seed.is_number_integer()) throw InputError(manifest, "run seed must be an integer");
  r.seed = seed.get<std::int64_t>();
  r.dir = json_text(entry, "dir", manifest);
  const fs::path dir = sweep / r.dir;
  if (!fs::exists(dir / "DONE")) {
    fs::path partial = dir, failed = dir;
    partial += ".partial";
    failed += ".failed";
    r.status = fs::exists(dir) || fs::exists(partial) ? RunStatus::kIncomplete
               : fs::exists(failed)                   ? RunStatus::kFailed
                                                      : RunStatus::kMissing;
    return r;
  }
  r.status = RunStatus::kComplete;
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) throw InputError(summary.string(), "missing in a complete run");
  r.summary =
      explorer::parse_run_summary(geometry::read_text_file(summary.string()), summary.string());
  if (r.summary.format != explorer::RunFormat::kExploration)
    throw InputError(summary.string(), "format is not fpx-exploration");
  if (const fs::path p = dir / "ate.json"; fs::exists(p))
    r.ate = parse_ate_json(geometry::read_text_file(p.string()), p.string());
  if (const fs::path p = dir / "coverage.csv"; fs::exists(p))
    r.coverage = parse_coverage_csv(geometry::read_text_file(p.string()), p.string());
  if (const fs::path p = dir / "reloc" / "reloc.json"; fs::exists(p)) {
    r.reloc = parse_reloc_json(geometry::read_text_file(p.string()), p.string());
    if (const fs::path q = dir / "reloc" / "queries.csv"; fs::exists(q)) {
      r.reloc->edges_per_query =
          parse_queries_csv(geometry::read_text_file(q.string()), q.string());
      if (r.reloc->edges_per_query.size() != r.reloc->queries)
        throw InputError(q.string(), std::to_string(r.reloc->edges_per_query.size()) +
                                         " queries, reloc.json says " +
                                         std::to_string(r.reloc->queries));
    }
  }
  if (fs::exists(dir / "gt.tum")) r.gt_tum = dir / "gt.tum";
  if (fs::exists(dir / "est.tum")) r.est_tum = dir / "est.tum";
  return r;
}

}  // namespace

SweepResults read_sweep(const fs::path& dir) {
  const fs::path manifest_path = dir / "manifest.json";
  const std::string manifest = manifest_path.string();
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "not a directory");
  if (!fs::exists(manifest_path))
    throw InputError(manifest, "missing: not a sweep directory (fpx sweep -o DIR writes it)");
  const json j =
      geometry::parse_json_object(geometry::read_text_file(manifest_path.string()), manifest);
  if (json_text(j, "format", manifest) != "fpx-sweep")
    throw InputError(manifest, "format is not fpx-sweep");
  SweepResults s;
  s.dir = dir;
  for (const char* key : {"envs", "planners", "seeds", "runs"})
    if (!json_member(j, key, manifest).is_array())
      throw InputError(manifest, std::string("'") + key + "' must be an array");
  for (const json& e : j.at("envs")) {
    if (!e.is_string()) throw InputError(manifest, "envs must be strings");
    s.envs.push_back(e.get<std::string>());
  }
  for (const json& p : j.at("planners")) {
    if (!p.is_string()) throw InputError(manifest, "planners must be strings");
    s.planners.push_back(p.get<std::string>());
  }
  for (const json& seed : j.at("seeds")) {
    if (!seed.is_number_integer()) throw InputError(manifest, "seeds must be integers");
    s.seeds.push_back(seed.get<std::int64_t>());
  }
  if (j.contains("fidelity")) {
    if (!j.at("fidelity").is_string()) throw InputError(manifest, "'fidelity' must be a string");
    s.fidelity = j.at("fidelity").get<std::string>();
  }
  for (const json& entry : j.at("runs")) {
    if (!entry.is_object()) throw InputError(manifest, "runs must be objects");
    s.runs.push_back(read_run(dir, entry, manifest));
  }
  // Envs and planners that only appear in runs are kept too, after the listed ones.
  for (const RunResult& r : s.runs) {
    if (std::find(s.envs.begin(), s.envs.end(), r.env) == s.envs.end()) s.envs.push_back(r.env);
    if (std::find(s.planners.begin(), s.planners.end(), r.planner) == s.planners.end())
      s.planners.push_back(r.planner);
  }
  return s;
}

}  // namespace fpx::evaluation

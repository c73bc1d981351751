#pragma once
// The results of a sweep directory (`fpx sweep -o DIR`), read from files:
// DIR/manifest.json lists the runs; each complete run (DIR/<run>/DONE) has the
// explore outputs (summary.json, coverage.csv, gt.tum, est.tum), ate.json and
// optionally reloc/reloc.json + reloc/queries.csv. Runs without DONE are kept
// as missing or incomplete, never dropped.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fpx/explorer/run_summary_record.hpp"

namespace fpx::evaluation {

enum class RunStatus {
  kComplete,    ///< DONE exists
  kIncomplete,  ///< the run directory (or its .partial) exists without DONE
  kFailed,      ///< only a .failed directory (a step failed; fpx sweep retries it)
  kMissing,     ///< no directory at all
};
const char* to_string(RunStatus status);

/// The run's summary.json, read by the library that writes it.
using explorer::FloorPlanLocalization;
using explorer::RunSummary;
using explorer::TranslationError;

/// ate.json (fpx eval ate --align se3 --json).
struct RunAte {
  std::size_t pairs = 0;
  double translation_rmse_m = 0.0;
  double rotation_rmse_deg = 0.0;
};

/// coverage.csv; wall_length_fraction is empty when the file has no such column.
struct CoverageSeries {
  std::vector<double> t_s;                   ///< [s]
  std::vector<double> free_area_fraction;    ///< 0..1
  std::vector<double> wall_length_fraction;  ///< 0..1, empty or one per row
};

/// reloc/reloc.json and reloc/queries.csv (fpx eval reloc).
struct RunReloc {
  std::size_t queries = 0;
  std::size_t localized = 0;
  double d_thresh_m = 0.0;
  std::vector<double> bin_edges_m;  ///< lower edges; the last bin is open ("and beyond")
  std::vector<double> counts;       ///< one per bin edge, localized queries only
  std::optional<double> error_mean_m;
  std::optional<double> error_median_m;
  /// queries.csv `edges` per query id (0..n-1); empty when the file is absent.
  std::vector<double> edges_per_query;
};

struct RunResult {
  std::string env;
  std::string planner;
  std::int64_t seed = 0;
  std::string dir;  ///< as listed in the manifest, relative to the sweep directory
  RunStatus status = RunStatus::kMissing;
  // Only for complete runs:
  RunSummary summary;
  std::optional<RunAte> ate;               ///< absent: ATE not evaluated (no ate.json)
  std::optional<RunReloc> reloc;           ///< absent: re-localization not evaluated
  std::optional<CoverageSeries> coverage;  ///< absent: no coverage.csv
  std::filesystem::path gt_tum;            ///< empty when the file is absent
  std::filesystem::path est_tum;           ///< empty when the file is absent
};

struct SweepResults {
  std::filesystem::path dir;
  std::vector<std::string> envs;      ///< manifest order
  std::vector<std::string> planners;  ///< manifest order
  std::vector<std::int64_t> seeds;
  std::vector<RunResult> runs;     ///< manifest order
  std::string fidelity = "ideal";  ///< the manifest's (older sweeps: ideal)
};

/// Reads the sweep. Throws geometry::InputError(file, what) when DIR has no
/// manifest.json or any file of a complete run is malformed.
SweepResults read_sweep(const std::filesystem::path& dir);

/// Parsers of single files, `file` names the file in errors (also used by tests).
RunAte parse_ate_json(const std::string& text, const std::string& file);
CoverageSeries parse_coverage_csv(const std::string& text, const std::string& file);
/// reloc.json; the histogram must have one count per bin edge.
RunReloc parse_reloc_json(const std::string& text, const std::string& file);
/// queries.csv: `edges` per query id; ids must be 0..n-1 (any order).
std::vector<double> parse_queries_csv(const std::string& text, const std::string& file);

}  // namespace fpx::evaluation

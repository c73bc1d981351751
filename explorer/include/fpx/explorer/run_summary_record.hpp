#pragma once
// Reading back a run's summary.json, both formats that run_summary.hpp writes
// ("fpx-simulation", "fpx-exploration"): the one reader of the file, for
// sweeps, reports and fpx eval reloc. Kept free of the simulation's types so
// that readers need not include them.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace fpx::explorer {

/// Translation figures of one trajectory against the truth, from summary.json [m].
struct TranslationError {
  double rmse_m = 0.0;
  double median_m = 0.0;
};

/// summary.json "localization" (dafp* runs): the floor-plan reference and the
/// odometry it corrects, each against the truth.
struct FloorPlanLocalization {
  std::size_t samples = 0;
  TranslationError floorplan;
  TranslationError odometry;
};

enum class RunFormat : std::uint8_t {
  kSimulation,   ///< "fpx-simulation" (fpx simulate)
  kExploration,  ///< "fpx-exploration" (fpx explore)
};

/// The parts of summary.json that sweeps, reports and fpx eval reloc read back.
struct RunSummary {
  RunFormat format = RunFormat::kExploration;
  std::string environment;
  std::string planner;  ///< exploration runs only
  std::uint64_t seed = 1;
  std::uint64_t world_seed = 0;
  bool diverged = false;
  double simulated_s = 0.0;         ///< [s]
  double free_area_fraction = 0.0;  ///< at the end of the run, 0..1 (exploration runs)
  std::optional<FloorPlanLocalization> localization;
  std::size_t loop_closures_accepted = 0;        ///< [-] (0 in older summaries)
  std::size_t false_loop_closures_accepted = 0;  ///< [-] (0 in older summaries)
};

/// Parses summary.json's text; InputError naming `file` and the key on a
/// missing or ill-typed field or an unknown format.
RunSummary parse_run_summary(const std::string& text, const std::string& file);
/// parse_run_summary of the file at `path`.
RunSummary read_run_summary(const std::string& path);

}  // namespace fpx::explorer

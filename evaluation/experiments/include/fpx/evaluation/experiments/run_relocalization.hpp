#pragma once
// The re-localization metric of a run directory (fpx eval reloc, and
// fpx.eval_reloc in Python): its keyframes.json against a query set of the
// same world, with the matcher the run's fidelity implies.

#include <string>

#include "fpx/evaluation/metrics/relocalization.hpp"

namespace fpx::evaluation {

struct RunRelocalization {
  RelocalizationResult result;
  RelocalizationConfig config;  ///< as used: the matcher detected from the run
  std::string name;             ///< "<environment>/<planner>/seed-<N>", or the run's folder
};

/// `run_dir` holds keyframes.json (and summary.json, checked when present:
/// the same environment and world seed as the queries); `queries` is a
/// directory from fpx queries or its queries.json. config.match is replaced
/// by the run's own (appearance words when its measurements carry them).
/// Throws geometry::InputError naming the file on bad or mismatched input.
RunRelocalization evaluate_run_relocalization(const std::string& run_dir,
                                              const std::string& queries,
                                              RelocalizationConfig config);

/// Writes reloc.json and queries.csv into `out_dir` (created if missing).
void write_run_relocalization(const std::string& out_dir, const RunRelocalization& r);

}  // namespace fpx::evaluation

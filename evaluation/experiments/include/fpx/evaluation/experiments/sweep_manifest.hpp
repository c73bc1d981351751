#pragma once
// DIR/manifest.json of a sweep (format "fpx-sweep", version 1): the grid and
// its runs, written atomically when the sweep starts. A sweep started again
// into the same DIR must have the same grid.

#include <filesystem>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_grid.hpp"

namespace fpx::evaluation {

struct SweepManifest {
  SweepGrid grid;
  std::vector<SweepRun> runs;  ///< expand_grid(grid)
};

SweepManifest make_manifest(const SweepGrid& grid);

/// {"format":"fpx-sweep","version":1,"envs":[..],"planners":[..],"seeds":[..],
///  "durations_s":{env: s},"queries":{"n":N,"seed":S},"d_thresh_m":5,"reloc":true,
///  "runs":[{"env","planner","seed","dir"},..]}
std::string manifest_json(const SweepManifest& manifest);

/// Parses manifest_json's output; throws InputError(file, ...) on anything else
/// (also when "runs" is not the expansion of the grid).
SweepManifest parse_manifest(const std::string& text, const std::string& file);

/// Reads DIR/manifest.json.
SweepManifest read_manifest(const std::filesystem::path& sweep_dir);

/// Empty when both describe the same sweep; else the first difference, e.g.
/// "planners are [rcp aep] here but [rcp] in the manifest".
std::string manifest_difference(const SweepManifest& wanted, const SweepManifest& existing);

/// Writes DIR/manifest.json atomically when DIR has none (DIR must then be
/// absent or hold nothing but lock files), or checks that the existing one
/// describes the same sweep. Throws InputError(DIR/manifest.json, ...) otherwise.
void establish_manifest(const std::filesystem::path& sweep_dir, const SweepManifest& manifest);

}  // namespace fpx::evaluation

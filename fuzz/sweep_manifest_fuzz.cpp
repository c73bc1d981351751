// Fuzzes evaluation::parse_manifest (a sweep manifest.json); what it accepts reads back.
#include <optional>

#include "fpx/evaluation/experiments/sweep_manifest.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_sweep_manifest(std::string_view input) {
  std::optional<evaluation::SweepManifest> manifest;
  expect_success_or_input_error(
      [&] { manifest = evaluation::parse_manifest(std::string(input), "manifest.json"); });
  if (!manifest) return;
  check(manifest->runs.size() == manifest->grid.envs.size() * manifest->grid.planners.size() *
                                     manifest->grid.seeds.size(),
        "runs are not the grid");
  check(evaluation::manifest_difference(*manifest, *manifest).empty(), "differs from itself");
  try {
    const auto again = evaluation::parse_manifest(evaluation::manifest_json(*manifest), "again");
    check(evaluation::manifest_difference(*manifest, again).empty(), "reads back different");
  } catch (const geometry::InputError& e) {
    check(false, std::string("the written manifest does not read back: ") + e.what());
  }
}

}  // namespace fpx::fuzz

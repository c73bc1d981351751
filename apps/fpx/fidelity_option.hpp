#pragma once
// --fidelity NAME|FILE.yaml, shared by simulate, explore, queries and sweep.

#include <CLI/CLI.hpp>
#include <string>

#include "fpx/explorer/sim/fidelity.hpp"

namespace fpx::cli {

inline void add_fidelity_option(CLI::App& command, std::string& fidelity) {
  command
      .add_option("--fidelity", fidelity,
                  "Simulation fidelity: ideal (the world is the plan, exact depth, places "
                  "matched by true landmark id, white drift, divergence known at once), "
                  "realistic, harsh, or a fidelity YAML (profile: NAME plus overrides; see "
                  "explorer/README.md)")
      ->capture_default_str();
}

/// The fidelity and the configs it sets; InputError on a bad name or file.
inline explorer::FidelityConfig apply_fidelity_option(const std::string& fidelity,
                                                      explorer::WorldConfig& world,
                                                      explorer::SimulationConfig& sim) {
  explorer::FidelityConfig f = explorer::read_fidelity(fidelity);
  explorer::apply_fidelity(f, world, sim);
  return f;
}

}  // namespace fpx::cli

// fpx tsp: solve a TSPLIB instance and write its tour.

#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "commands.hpp"
#include "fpx/coverage/tsp.hpp"
#include "fpx/coverage/tsplib.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::cli {

namespace {

struct TspOptions {
  std::string input;
  std::string output;
  std::string tour;
  coverage::TspConfig config;
};

// --tour: check a given tour against the instance and print its length.
void evaluate_tour(const TspOptions& o, const coverage::TsplibInstance& instance) {
  const auto tour = coverage::read_tsplib_tour(o.tour);
  if (tour.order.size() != instance.dimension)
    throw geometry::InputError(o.tour, "tour has " + std::to_string(tour.order.size()) +
                                           " nodes, the instance " +
                                           std::to_string(instance.dimension));
  const double length = coverage::tour_length(instance.distances(), tour.order);
  std::printf("length %lld\n", static_cast<long long>(length + 0.5));
}

void run_tsp(const TspOptions& o) {
  const auto instance = coverage::read_tsplib(o.input);
  if (!o.tour.empty()) return evaluate_tour(o, instance);
  if (o.output.empty()) throw geometry::InputError(o.input, "-o FILE.tour is required (or --tour)");
  const auto result = coverage::solve_tsp_tour(instance.distances(), o.config);
  const long long length = static_cast<long long>(result.length + 0.5);
  const std::string name =
      instance.name.empty() ? std::filesystem::path(o.input).stem().string() : instance.name;
  coverage::write_tsplib_tour(o.output, name + ".tour", result.order,
                              "length " + std::to_string(length) + " (fpx tsp, seed " +
                                  std::to_string(o.config.seed) + ")");
  std::printf("length %lld\nseconds %.3f\niterations %llu\n", length, result.seconds,
              static_cast<unsigned long long>(result.iterations));
}

}  // namespace

void add_tsp_command(CLI::App& app) {
  auto opts = std::make_shared<TspOptions>();
  auto* cmd = app.add_subcommand(
      "tsp",
      "Solve a symmetric TSPLIB instance (EUC_2D, CEIL_2D, ATT, GEO, EXPLICIT) by iterated "
      "Lin-Kernighan/Or-opt local search and write the tour as a TSPLIB TOUR file. Prints the tour "
      "length (TSPLIB integer distances), the seconds taken and the kicks done. With --tour, "
      "checks and measures a "
      "given tour instead.");
  cmd->add_option("file", opts->input, "TSPLIB .tsp instance")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "TSPLIB .tour file to write (atomically)");
  cmd->add_option("--tour", opts->tour,
                  "Do not solve: read this TSPLIB tour, check that it is a permutation of the "
                  "instance's nodes and print its length")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-iterations", opts->config.max_iterations,
                  "Double-bridge kicks of the iterated local search; deterministic stopping "
                  "rule (0 = local search only; unbounded when only --time-limit is given)")
      ->capture_default_str();
  cmd->add_option("--time-limit", opts->config.time_limit_s,
                  "Wall-clock limit [s], 0 = none; when it stops the run first the result "
                  "depends on the machine")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", opts->config.seed, "Seed of the kicks' random generator")
      ->capture_default_str();
  cmd->add_option("--neighbours", opts->config.neighbours,
                  "Candidate neighbours per node for the moves")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->callback([opts, cmd] {
    // A time limit alone means "use it": no kick count stops the run first.
    if (opts->config.time_limit_s > 0.0 && cmd->count("--max-iterations") == 0)
      opts->config.max_iterations = std::numeric_limits<std::uint64_t>::max();
    run_tsp(*opts);
  });
}

}  // namespace fpx::cli

// fpx eval reloc RUN_DIR --queries QDIR -o OUT: the re-localization metric of
// a run's map against a query set (reloc.json, queries.csv).

#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "fpx/evaluation/experiments/run_relocalization.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::cli {
namespace {

struct RelocOptions {
  std::string run;
  std::string queries;
  std::string output;
  std::string align = "posyaw";
  double max_view_angle_deg = 30.0;
  evaluation::RelocalizationConfig config;
};

void run_reloc(RelocOptions o) {
  try {
    o.config.alignment = evaluation::parse_alignment(o.align);
  } catch (const std::invalid_argument&) {
    throw geometry::InputError("--align", "must be none, se3, sim3 or posyaw");
  }
  o.config.max_view_angle_rad = o.max_view_angle_deg * std::numbers::pi / 180.0;
  const evaluation::RunRelocalization run =
      evaluation::evaluate_run_relocalization(o.run, o.queries, o.config);
  evaluation::write_run_relocalization(o.output, run);
  const evaluation::RelocalizationResult& r = run.result;
  std::printf(
      "%zu of %zu queries localized (%zu map landmarks); error mean %.2f m, median %.2f m\n",
      r.localized, r.queries.size(), r.map_landmarks, r.mean_error_m, r.median_error_m);
  std::printf("error [m]  ");
  for (int b = 0; b < 7; ++b) std::printf(" %d-%d", b, b + 1);
  std::printf("  >=7\nqueries    ");
  for (int b = 0; b < 8; ++b) std::printf(" %3zu", r.histogram[std::size_t(b)]);
  std::printf("\n");
}

}  // namespace

void add_eval_reloc_command(CLI::App& eval) {
  auto o = std::make_shared<RelocOptions>();
  CLI::App* c = eval.add_subcommand(
      "reloc",
      "Re-localization metric: localize every query keyframe in the run's map (landmarks placed "
      "from the optimized keyframes; by appearance words when the run has them, else by landmark "
      "id from a similar viewpoint; RANSAC 3D-3D fit), drop "
      "edges longer than --d-thresh, count a query localized with --min-edges edges, align its "
      "odometry onto the matched map positions and score the mean distance of its keyframes to "
      "ground truth. Writes OUT/reloc.json (number localized, histogram in 1 m bins to 7 m) and "
      "OUT/queries.csv (query,localized,keyframes,edges,inliers,error_m).");
  c->add_option("run", o->run, "Run directory (keyframes.json; summary.json is checked)")
      ->required();
  c->add_option("--queries", o->queries, "Query set: a directory from fpx queries, or queries.json")
      ->required();
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  c->add_option("--d-thresh", o->config.d_thresh_m, "Drop edges longer than this [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--min-edges", o->config.min_edges, "Edges needed to localize a query")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--max-view-angle", o->max_view_angle_deg,
                "A match needs a mapped viewpoint within this angle [deg]")
      ->capture_default_str();
  c->add_option("--align", o->align, "Alignment of a query onto its edges: posyaw, se3, sim3")
      ->capture_default_str();
  c->add_option("--seed", o->config.seed, "Seed of the RANSAC draws")->capture_default_str();
  c->callback([o] { run_reloc(*o); });
}

}  // namespace fpx::cli

// fpx coverage PLAN --trajectory T.tum|route.json -o DIR: what a range- and
// FOV-limited sensor sees along a trajectory, as report.json, coverage.csv,
// heatmap.csv, coverage.svg and a self-contained report.html.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "fpx/coverage/coverage_exact.hpp"
#include "fpx/coverage/coverage_report.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

constexpr double kRadian = std::numbers::pi / 180.0;

struct CoverageOptions {
  ImportOptions plan;
  std::string trajectory;
  std::string output;
  double range_m = 5.0;
  double fov_deg = 90.0;
  double mount_yaw_deg = 0.0;
  double step_m = 0.25;
  double step_deg = 10.0;
  double chord_error_m = 0.01;
  double speed_mps = 1.0;
  double yaw_rate_degps = 90.0;
  double min_unseen_area_m2 = 0.05;
  double heat_cell_m = 0.1;
  bool heat_map = false;
  bool progress = false;
  double scale = 20.0;
};

void run_coverage(const CoverageOptions& o) {
  const floorplan::Plan plan = o.plan.import();
  auto bad = [&](const std::string& what) { throw geometry::InputError(o.trajectory, what); };
  if (!(o.range_m > 0.0) || !std::isfinite(o.range_m)) bad("--range must be a finite number > 0");
  if (!(o.fov_deg > 0.0) || o.fov_deg > 360.0) bad("--fov must be in (0, 360] degrees");
  if (!(o.step_m > 0.0) || !(o.step_deg > 0.0)) bad("--step and --step-angle must be > 0");
  if (!(o.speed_mps > 0.0) || !(o.yaw_rate_degps > 0.0)) bad("--speed and --yaw-rate must be > 0");
  if (!(o.chord_error_m > 0.0)) bad("--chord-error must be > 0");

  const coverage::Trajectory trajectory =
      coverage::read_coverage_trajectory(o.trajectory, {o.speed_mps, o.yaw_rate_degps * kRadian});
  if (trajectory.poses.empty()) bad("no pose in the trajectory");
  coverage::SamplingConfig sampling{o.step_m, o.step_deg * kRadian};
  const auto samples = coverage::sample_trajectory(trajectory, sampling);

  coverage::CoverageConfig config;
  config.sensor.range_m = o.range_m;
  config.sensor.fov_rad = o.fov_deg >= 360.0 ? 2.0 * std::numbers::pi : o.fov_deg * kRadian;
  config.sensor.mount_yaw_rad = o.mount_yaw_deg * kRadian;
  config.sensor.max_chord_error_m = o.chord_error_m;
  config.min_unseen_area_m2 = o.min_unseen_area_m2;
  config.heat_cell_m = o.heat_cell_m;
  if (o.progress || ::isatty(STDERR_FILENO)) config.progress = ProgressBar{"coverage"};
  const coverage::CoverageResult result = coverage::compute_coverage(plan, samples, config);
  if (result.poses_outside == result.samples.size())
    bad("all " + std::to_string(result.samples.size()) +
        " poses lie outside the plan's free space");
  if (result.poses_outside > 0)
    std::fprintf(stderr,
                 "fpx: warning: %s: %zu of %zu poses lie outside the free space and see nothing\n",
                 o.trajectory.c_str(), result.poses_outside, result.samples.size());

  coverage::CoverageSvgStyle style;
  style.pixels_per_metre = o.scale;
  style.heat_map = o.heat_map;
  const coverage::CoverageReport report{plan,     result,       samples,     config.sensor,
                                        sampling, o.plan.input, o.trajectory};
  coverage::write_coverage_report(o.output, report, style);
  std::printf(
      "area %.2f%% (%.2f of %.2f m2)\nwalls %.2f%% (%.2f of %.2f m)\npath %.2f m, %.2f s, %zu "
      "poses\n",
      100.0 * result.area_fraction, result.seen_area_m2, result.free_area_m2,
      100.0 * result.wall_fraction, result.seen_wall_length_m, result.wall_length_m,
      result.path_length_m, result.duration_s, result.samples.size());
  std::printf(
      "unseen regions %zu\nwrote "
      "%s/{report.json,coverage.csv,heatmap.csv,coverage.svg,report.html}\n",
      result.unseen_regions.size(), o.output.c_str());
}

}  // namespace

void add_coverage_command(CLI::App& app) {
  auto o = std::make_shared<CoverageOptions>();
  CLI::App* c = app.add_subcommand(
      "coverage",
      "What a range- and FOV-limited sensor sees along a trajectory: seen free area and wall "
      "length "
      "(exact visibility polygons, exact union), coverage over time and distance, unseen regions, "
      "a heat "
      "map. Writes report.json, coverage.csv, heatmap.csv, coverage.svg and report.html into DIR.");
  add_import_options(*c, o->plan);
  c->add_option("--trajectory", o->trajectory,
                "TUM file (t x y z qx qy qz qw; yaw from the quaternion) or route.json (\"path\": "
                "[[x, y], ...]; "
                "heading along the motion)")
      ->required();
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  c->add_option("--range", o->range_m, "Sensor range [m]")->capture_default_str();
  c->add_option("--fov", o->fov_deg, "Horizontal field of view [deg], 360 = all around")
      ->capture_default_str();
  c->add_option("--mount-yaw", o->mount_yaw_deg, "Sensor axis relative to the heading [deg]")
      ->capture_default_str();
  c->add_option("--step", o->step_m, "Max travel between evaluated poses [m]")
      ->capture_default_str();
  c->add_option("--step-angle", o->step_deg, "Max heading change between evaluated poses [deg]")
      ->capture_default_str();
  c->add_option("--chord-error", o->chord_error_m,
                "Max sagitta of the range arc's polygon chords [m]")
      ->capture_default_str();
  c->add_option("--speed", o->speed_mps,
                "route.json only: travel speed used for the time axis [m/s]")
      ->capture_default_str();
  c->add_option("--yaw-rate", o->yaw_rate_degps,
                "route.json only: turn rate in place at corners [deg/s]")
      ->capture_default_str();
  c->add_option("--min-unseen-area", o->min_unseen_area_m2,
                "Unseen regions smaller than this are not listed [m^2]")
      ->capture_default_str();
  c->add_option("--heat-cell", o->heat_cell_m, "Heat map cell size [m]; 0 = no heat map")
      ->capture_default_str();
  c->add_flag("--heat-map", o->heat_map,
              "Draw the heat map (how often each cell was seen) in coverage.svg");
  c->add_flag("--progress", o->progress,
              "Show a progress bar on stderr even when it is not a terminal");
  c->add_option("--scale", o->scale, "Pixels per metre of coverage.svg")->capture_default_str();
  c->callback([o] { run_coverage(*o); });
}

}  // namespace fpx::cli

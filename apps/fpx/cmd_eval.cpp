// fpx eval ate|rpe: trajectory error of an estimate against ground truth
// (TUM/KITTI/EuRoC files), matching evo and the TUM RGB-D scripts.

#include <charconv>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "fpx/evaluation/metrics/association.hpp"
#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/evaluation/metrics/rpe.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "fpx/geometry/umeyama.hpp"

namespace fpx::cli {
namespace {

std::string shortest(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

struct EvalOptions {
  std::string gt;              // ground-truth file
  std::string est;             // estimate file
  std::string format = "tum";  // of both files unless est_format is given
  std::string est_format;      // empty: same as format
  std::string align;           // alignment mode
  double max_dt = 0.02;        // [s] association threshold
  double offset = 0.0;         // [s] added to the estimate's stamps
  bool json = false;           // print JSON instead of a table
  std::string save_aligned;    // optional TUM output of the aligned estimate
};

void add_common_options(CLI::App& c, EvalOptions& o, const char* default_align) {
  o.align = default_align;
  c.add_option("--gt", o.gt, "Ground-truth trajectory file")->required();
  c.add_option("--est", o.est, "Estimated trajectory file")->required();
  c.add_option("--format", o.format,
               "File format: tum ('t tx ty tz qx qy qz qw'), kitti (3x4 row-major per line, "
               "index association) or euroc (groundtruth CSV, ns, q as w x y z)")
      ->check(CLI::IsMember({"tum", "kitti", "euroc"}))
      ->capture_default_str();
  c.add_option("--est-format", o.est_format,
               "Format of the estimate when it differs from --format (e.g. euroc gt, tum estimate)")
      ->check(CLI::IsMember({"tum", "kitti", "euroc"}));
  c.add_option("--align", o.align,
               "Alignment of the estimate onto ground truth: none, se3 (Umeyama), sim3 (Umeyama "
               "with scale) or posyaw (yaw + translation)")
      ->check(CLI::IsMember({"none", "se3", "sim3", "posyaw"}))
      ->capture_default_str();
  c.add_option("--max-dt", o.max_dt,
               "Largest timestamp difference for associating poses [s] (TUM associate.py)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c.add_option("--offset", o.offset, "Time offset added to the estimate's stamps [s]")
      ->capture_default_str();
  c.add_flag("--json", o.json,
             "Print JSON {pairs, scale, translation{rmse,mean,median,std,min,max,sse}, "
             "rotation_deg{...}}");
  c.add_option("--save-aligned", o.save_aligned,
               "Also write the whole estimate, aligned onto ground truth, as a TUM file");
}

// Reads both files and returns the associated pairs.
evaluation::SynchronizedPair load(const EvalOptions& o, geometry::Trajectory& est_full) {
  const auto gt_format = geometry::parse_trajectory_format(o.format);
  const auto est_format =
      geometry::parse_trajectory_format(o.est_format.empty() ? o.format : o.est_format);
  const geometry::Trajectory gt = geometry::read_trajectory(o.gt, gt_format);
  est_full = geometry::read_trajectory(o.est, est_format);
  const bool gt_kitti = gt_format == geometry::TrajectoryFormat::kitti;
  const bool est_kitti = est_format == geometry::TrajectoryFormat::kitti;
  if (gt_kitti != est_kitti)
    throw geometry::InputError(o.est,
                               "KITTI files have no timestamps; both trajectories must be KITTI");
  evaluation::Association pairs;
  if (gt_kitti) {
    if (gt.size() != est_full.size())
      throw geometry::InputError(o.est, "has " + std::to_string(est_full.size()) +
                                            " poses but the KITTI ground truth has " +
                                            std::to_string(gt.size()) +
                                            " (index association needs equal lengths)");
    pairs = evaluation::associate_by_index(gt, est_full);
  } else {
    pairs = evaluation::associate_by_time(gt, est_full, {.max_dt = o.max_dt, .offset = o.offset});
    if (pairs.empty())
      throw geometry::InputError(
          o.est, "no pose is within " + shortest(o.max_dt) +
                     " s of a ground-truth pose (check the time base, --offset or --max-dt)");
  }
  return evaluation::synchronize(gt, est_full, pairs);
}

// Alignment and RPE failures are about the user's files: report them as InputError.
template <typename F>
auto as_input_error(const EvalOptions& o, std::size_t pairs, F&& f) {
  try {
    return f();
  } catch (const geometry::DegenerateAlignment& e) {
    throw geometry::InputError(o.est, "cannot align (" + o.align + ") with " +
                                          std::to_string(pairs) + " associated poses: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw geometry::InputError(o.est, e.what());
  }
}

nlohmann::ordered_json stats_json(const evaluation::ErrorStatistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"sse", s.sse}};
}

void print_result(const char* title, const EvalOptions& o, std::size_t pairs, double scale,
                  const evaluation::ErrorStatistics& t, const evaluation::ErrorStatistics& r,
                  const std::string& extra) {
  if (o.json) {
    const nlohmann::ordered_json j = {{"pairs", pairs},
                                      {"scale", scale},
                                      {"translation", stats_json(t)},
                                      {"rotation_deg", stats_json(r)}};
    std::cout << j.dump(2) << '\n';
    return;
  }
  std::printf("%s\n  ground truth  %s\n  estimate      %s\n", title, o.gt.c_str(), o.est.c_str());
  std::printf("  alignment     %s (scale %.6f)\n  pairs         %zu%s\n", o.align.c_str(), scale,
              pairs, extra.c_str());
  std::printf("  %-8s %16s %16s\n", "", "translation [m]", "rotation [deg]");
  const auto row = [](const char* name, double a, double b) {
    std::printf("  %-8s %16.6f %16.6f\n", name, a, b);
  };
  row("rmse", t.rmse, r.rmse);
  row("mean", t.mean, r.mean);
  row("median", t.median, r.median);
  row("std", t.std, r.std);
  row("min", t.min, r.min);
  row("max", t.max, r.max);
  row("sse", t.sse, r.sse);
}

void save_aligned(const EvalOptions& o, const geometry::Trajectory& est_full,
                  const geometry::Sim3& s) {
  if (!o.save_aligned.empty())
    geometry::write_tum(o.save_aligned, evaluation::transform(est_full, s));
}

void add_ate(CLI::App& eval) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* c = eval.add_subcommand(
      "ate",
      "Absolute trajectory error: align the estimate, compare associated positions and "
      "orientations");
  add_common_options(*c, *o, "se3");
  c->callback([o] {
    geometry::Trajectory est_full;
    const auto sync = load(*o, est_full);
    const auto r = as_input_error(*o, sync.a.size(), [&] {
      return evaluation::compute_ate(sync.a, sync.b,
                                     {.alignment = evaluation::parse_alignment(o->align)});
    });
    save_aligned(*o, est_full, r.alignment);
    print_result("ATE", *o, r.pairs, r.alignment.scale, r.translation, r.rotation_deg, "");
  });
}

void add_rpe(CLI::App& eval) {
  auto o = std::make_shared<EvalOptions>();
  auto delta = std::make_shared<double>(1.0);
  auto unit = std::make_shared<std::string>("frames");
  CLI::App* c = eval.add_subcommand(
      "rpe", "Relative pose error over pose pairs delta apart (evo_rpe, consecutive pairs)");
  add_common_options(*c, *o, "none");
  c->add_option("--delta", *delta,
                "Pair spacing: a whole number of associated poses, or a travelled path [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--delta-unit", *unit, "Unit of --delta: frames or m")
      ->check(CLI::IsMember({"frames", "m"}))
      ->capture_default_str();
  c->callback([o, delta, unit] {
    geometry::Trajectory est_full;
    const auto sync = load(*o, est_full);
    const auto r = as_input_error(*o, sync.a.size(), [&] {
      return evaluation::compute_rpe(
          sync.a, sync.b,
          {.delta = *delta,
           .unit = *unit == "m" ? evaluation::DeltaUnit::metres : evaluation::DeltaUnit::frames,
           .alignment = evaluation::parse_alignment(o->align)});
    });
    save_aligned(*o, est_full, r.alignment);
    char extra[96];
    std::snprintf(extra, sizeof extra, " (delta %g %s)", *delta, unit->c_str());
    print_result("RPE", *o, r.pairs, r.alignment.scale, r.translation, r.rotation_deg, extra);
  });
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* eval =
      app.add_subcommand("eval",
                         "Evaluate a run: trajectory error against ground truth (ATE, RPE) and the "
                         "re-localization metric of its map (reloc)");
  eval->require_subcommand(1);
  add_ate(*eval);
  add_rpe(*eval);
  add_eval_reloc_command(*eval);
}

}  // namespace fpx::cli

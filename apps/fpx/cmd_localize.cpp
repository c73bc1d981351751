// fpx localize RUN_DIR --plan PLAN -o DIR: replays a run's depth frames (the
// mapping camera rendered again at the logged true poses, placed with the
// logged estimates) through the floor-plan localizer, and reports its planar
// errors next to the odometry's.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fpx/evaluation/metrics/planar_error.hpp"
#include "fpx/explorer/planning/floorplan_reference.hpp"
#include "fpx/explorer/run_summary.hpp"
#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "import_options.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

struct LocalizeOptions {
  std::string run_dir;
  ImportOptions plan;
  std::string env;  // default: the run's summary.json
  std::string output;
  double rate_hz = 2.0;
};

void run_localize(const LocalizeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path run(o.run_dir);
  const fs::path summary_path = run / "summary.json";
  if (!fs::is_directory(run)) throw geometry::InputError(o.run_dir, "not a run folder");
  std::ifstream summary_in(summary_path);
  if (!summary_in) throw geometry::InputError(summary_path.string(), "missing (not a run folder?)");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(summary_in);
  } catch (const nlohmann::json::exception&) {
    throw geometry::InputError(summary_path.string(), "not valid JSON");
  }
  std::string env = o.env;
  if (env.empty()) {
    if (!summary.contains("environment") || !summary["environment"].is_string())
      throw geometry::InputError(summary_path.string(), "no \"environment\"; give --env");
    env = summary["environment"].get<std::string>();
  }
  const std::uint64_t world_seed = summary.value("world_seed", std::uint64_t{0});
  const geometry::Trajectory gt = geometry::read_tum((run / "gt.tum").string());
  const geometry::Trajectory est = geometry::read_tum((run / "est.tum").string());
  const geometry::Trajectory odom = geometry::read_tum((run / "odom.tum").string());
  for (const auto& [name, t] : {std::pair{"est.tum", &est}, std::pair{"odom.tum", &odom}}) {
    const std::string file = (run / name).string();
    if (t->size() != gt.size())
      throw geometry::InputError(file, "has " + std::to_string(t->size()) + " poses, gt.tum " +
                                           std::to_string(gt.size()) + " (not the same run?)");
    for (std::size_t k = 0; k < gt.size(); ++k)
      if (std::abs(gt.stamps[k] - t->stamps[k]) > 1e-6)
        throw geometry::InputError(file,
                                   "line " + std::to_string(k + 1) + ": stamp differs from gt.tum");
  }

  const floorplan::Plan plan = o.plan.import();
  const explorer::World world(floorplan::import_environment(env), explorer::WorldConfig{},
                              world_seed);
  const explorer::MappingConfig mapping;
  const render::DepthCamera camera(mapping.camera);
  const geometry::SE3 T_B_C = mapping.camera.T_B_C;
  explorer::FloorPlanReference reference(plan);

  geometry::Trajectory truth, floorplan_estimate, odometry;
  ProgressBar bar("localize");
  double next_t = gt.stamps.front();
  for (std::size_t k = 0; k < gt.size(); ++k) {
    if (gt.stamps[k] + 1e-9 < next_t) continue;
    next_t = gt.stamps[k] + 1.0 / o.rate_hz;
    const geometry::SE3& T_true = gt.poses[k];
    const geometry::SE3& T_est = est.poses[k];
    const render::DepthImage image = camera.render(world.scene(), T_true * T_B_C);
    reference.add_scan(odom.poses[k], T_est, T_B_C, image, camera);
    truth.push_back(gt.stamps[k], T_true);
    floorplan_estimate.push_back(gt.stamps[k], reference.corrected_pose(odom.poses[k], T_est));
    odometry.push_back(gt.stamps[k], T_est);
    if (k % 50 == 0) bar(k + 1, gt.size());
  }
  bar(gt.size(), gt.size());

  const fs::path out(o.output);
  fs::create_directories(out);
  const auto& st = reference.stats();
  const auto fp = evaluation::planar_error(truth, floorplan_estimate);
  const auto od = evaluation::planar_error(truth, odometry);
  nlohmann::ordered_json j;
  j["format"] = "fpx-localization";
  j["version"] = 1;
  j["run"] = o.run_dir;
  j["environment"] = env;
  j["samples"] = truth.size();
  j["rate_hz"] = o.rate_hz;
  j["updates"] = explorer::localization_updates_json(st);
  j["floorplan"] = explorer::planar_error_json(fp);
  j["odometry"] = explorer::planar_error_json(od);
  geometry::write_tum((out / "floorplan.tum").string(), floorplan_estimate);
  geometry::write_tum((out / "odometry.tum").string(), odometry);
  geometry::write_file_atomically((out / "localization.json").string(), j.dump(2) + "\n");
  std::printf("floor plan: median %.3f m, rmse %.3f m, max %.3f m, yaw median %.2f deg\n",
              fp.translation.median, fp.translation.rmse, fp.translation.max, fp.yaw_deg.median);
  std::printf("odometry:   median %.3f m, rmse %.3f m, max %.3f m, yaw median %.2f deg\n",
              od.translation.median, od.translation.rmse, od.translation.max, od.yaw_deg.median);
  std::printf(
      "%zu of %zu updates accepted; wrote %s/{localization.json,floorplan.tum,odometry.tum}\n",
      st.by_status[0], st.attempts, o.output.c_str());
}

}  // namespace

void add_localize_command(CLI::App& app) {
  auto o = std::make_shared<LocalizeOptions>();
  CLI::App* c = app.add_subcommand(
      "localize",
      "Replay a run's depth frames through the floor-plan localizer; errors against ground truth "
      "next to the odometry's (localization.json, floorplan.tum, odometry.tum)");
  c->add_option(
       "run", o->run_dir,
       "Run folder of fpx explore or fpx simulate (summary.json, gt.tum, est.tum, odom.tum)")
      ->required();
  add_import_options(*c, o->plan, "--plan");
  c->add_option("--env", o->env,
                "Environment the run flew in, for rendering (default: the run's summary.json)");
  c->add_option("--rate", o->rate_hz,
                "Depth frames per simulated second (default 2, the mapping rate)");
  c->add_option("-o,--output", o->output, "Output folder")->required();
  c->callback([o] { run_localize(*o); });
}

}  // namespace fpx::cli

#pragma once
// A hand-made sweep directory for the report tests: env maze, planners rcp and
// dafp, seeds 1 and 2, plus a listed rcp seed 3 that was never run. The values
// are chosen so that every aggregate can be worked out by hand (see the tests).

#include <filesystem>
#include <fstream>
#include <string>

namespace fpx::test {

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string synthetic_summary(const std::string& planner, bool diverged,
                                     const std::string& localization = "") {
  return R"({"format":"fpx-exploration","version":1,"environment":"maze","planner":")" + planner +
         R"(","oracle":false,"seed":1,"world_seed":1,"simulated_s":3.0,)" +
         R"("distance_m":10.0,"free_area_fraction":0.5,"free_area_m2":100.0,"keyframes":5,)" +
         R"("loop_closures":1,"diverged":)" + (diverged ? "true" : "false") +
         R"(,"collisions":0,"ate_online":{"rmse_m":0.1,"max_m":0.2})" + localization +
         R"(,"wall_time_s":1.0,"real_time_factor":3.0})";
}

inline std::string synthetic_localization(double fp_rmse, double fp_median, double od_rmse,
                                          double od_median) {
  auto block = [](double rmse, double median) {
    return R"({"translation":{"rmse_m":)" + std::to_string(rmse) + R"(,"mean_m":1.0,"median_m":)" +
           std::to_string(median) +
           R"(,"max_m":9.0},"yaw":{"rmse_deg":1,"mean_deg":1,"median_deg":1,"max_deg":2}})";
  };
  return R"(,"localization":{"samples":30,"updates":{"attempts":3},"floorplan":)" +
         block(fp_rmse, fp_median) + R"(,"odometry":)" + block(od_rmse, od_median) + "}";
}

inline std::string synthetic_ate(double translation_rmse, double rotation_rmse) {
  return R"({"pairs":30,"scale":1.0,"translation":{"rmse":)" + std::to_string(translation_rmse) +
         R"(,"mean":0,"median":0,"std":0,"min":0,"max":0,"sse":0},"rotation_deg":{"rmse":)" +
         std::to_string(rotation_rmse) +
         R"(,"mean":0,"median":0,"std":0,"min":0,"max":0,"sse":0}})";
}

inline std::string synthetic_reloc(int localized, const std::string& counts) {
  return R"({"format":"fpx-reloc","version":1,"run":"x","queries":20,"localized":)" +
         std::to_string(localized) +
         R"(,"d_thresh_m":5.0,"histogram":{"bin_edges_m":[0,1,2,3,4,5,6,7],"counts":[)" + counts +
         R"(]},"error_m":{"mean":1.5,"median":1.2},"keyframes_localized":40})";
}

/// queries.csv of 20 queries whose `edges` are edges(q).
template <typename F>
std::string synthetic_queries_csv(F edges) {
  std::string csv = "query,localized,keyframes,edges,inliers,error_m\n";
  for (int q = 0; q < 20; ++q)
    csv += std::to_string(q) + ",1,5," + std::to_string(edges(q)) + ",30,1.0\n";
  return csv;
}

/// Writes the sweep into `dir` (which must exist).
///  rcp  seed 1: reloc 10 of 20, counts 2 3 1 1 1 0 1 1; edges q%3; ATE 0.5 m / 2 deg;
///               coverage t 0 1 2 -> 0 0.1 0.2 (no wall column)
///  rcp  seed 2: reloc 14 of 20, counts 4 5 1 2 0 1 0 1; edges 2(q%3); ATE 1.5 m / 4 deg;
///               coverage t 0 1 2 3 -> 0 0.3 0.4 0.5, walls 0 0.2 0.4 0.6
///  rcp  seed 3: listed, never run (missing)
///  dafp seed 1: diverged; reloc 8 of 20, counts 8 0 0 0 0 0 0 0; edges 1; ATE 9 m / 9 deg;
///               floor plan rmse 2 median 1.5, odometry rmse 3 median 2.5
///  dafp seed 2: no reloc (not evaluated); ATE 0.8 m / 3 deg;
///               floor plan rmse 4 median 2.5, odometry rmse 1 median 0.5
inline void write_synthetic_sweep(const std::filesystem::path& dir) {
  write_text(dir / "manifest.json",
             R"({"format":"fpx-sweep","version":1,"envs":["maze"],"planners":["rcp","dafp"],)"
             R"("seeds":[1,2,3],"durations_s":{"maze":3},"queries":{"n":20,"seed":1},"runs":[)"
             R"({"env":"maze","planner":"rcp","seed":1,"dir":"runs/maze/rcp/seed-1"},)"
             R"({"env":"maze","planner":"rcp","seed":2,"dir":"runs/maze/rcp/seed-2"},)"
             R"({"env":"maze","planner":"rcp","seed":3,"dir":"runs/maze/rcp/seed-3"},)"
             R"({"env":"maze","planner":"dafp","seed":1,"dir":"runs/maze/dafp/seed-1"},)"
             R"({"env":"maze","planner":"dafp","seed":2,"dir":"runs/maze/dafp/seed-2"}]})");
  const std::string tum = "0 0 0 1 0 0 0 1\n1 2 1 1 0 0 0 1\n2 4 3 1 0 0 0 1\n";
  const auto run = [&](const std::string& planner, int seed) {
    const auto d = dir / "runs" / "maze" / planner / ("seed-" + std::to_string(seed));
    write_text(d / "gt.tum", tum);
    write_text(d / "est.tum", tum);
    write_text(d / "DONE", "");
    return d;
  };
  auto d = run("rcp", 1);
  write_text(d / "summary.json", synthetic_summary("rcp", false));
  write_text(d / "ate.json", synthetic_ate(0.5, 2.0));
  write_text(d / "coverage.csv", "t_s,free_area_fraction\n0,0\n1,0.1\n2,0.2\n");
  write_text(d / "reloc" / "reloc.json", synthetic_reloc(10, "2,3,1,1,1,0,1,1"));
  write_text(d / "reloc" / "queries.csv", synthetic_queries_csv([](int q) { return q % 3; }));
  d = run("rcp", 2);
  write_text(d / "summary.json", synthetic_summary("rcp", false));
  write_text(d / "ate.json", synthetic_ate(1.5, 4.0));
  write_text(
      d / "coverage.csv",
      "t_s,free_area_fraction,wall_length_fraction\n0,0,0\n1,0.3,0.2\n2,0.4,0.4\n3,0.5,0.6\n");
  write_text(d / "reloc" / "reloc.json", synthetic_reloc(14, "4,5,1,2,0,1,0,1"));
  write_text(d / "reloc" / "queries.csv", synthetic_queries_csv([](int q) { return 2 * (q % 3); }));
  d = run("dafp", 1);
  write_text(d / "summary.json",
             synthetic_summary("dafp", true, synthetic_localization(2, 1.5, 3, 2.5)));
  write_text(d / "ate.json", synthetic_ate(9.0, 9.0));
  write_text(d / "coverage.csv", "t_s,free_area_fraction\n0,0\n1,0.2\n");
  write_text(d / "reloc" / "reloc.json", synthetic_reloc(8, "8,0,0,0,0,0,0,0"));
  write_text(d / "reloc" / "queries.csv", synthetic_queries_csv([](int) { return 1; }));
  d = run("dafp", 2);
  write_text(d / "summary.json",
             synthetic_summary("dafp", false, synthetic_localization(4, 2.5, 1, 0.5)));
  write_text(d / "ate.json", synthetic_ate(0.8, 3.0));
  write_text(d / "coverage.csv", "t_s,free_area_fraction\n0,0\n1,0.4\n");
}

}  // namespace fpx::test

// fpx report on a hand-made sweep (tests/evaluation/synthetic_sweep.hpp): the
// numbers in summary.json, the CSV tables, bad input, SVG well-formedness and
// the page in headless Chromium.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "evaluation/synthetic_sweep.hpp"

namespace fpx::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kT1 = 12.706204736;  // t(0.975, 1 dof)

const json& planner_json(const json& summary, const std::string& name) {
  for (const json& p : summary.at("environments").at(0).at("planners"))
    if (p.at("planner") == name) return p;
  throw std::runtime_error("no planner " + name);
}

bool have(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(ReportCli, SummaryJsonHasTheHandComputedNumbers) {
  TempDir tmp("report_cli");
  write_synthetic_sweep(tmp.path() / "sweep");
  const CommandResult r = run_fpx("report sweep -o out/report.html", tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = json::parse(read_text(tmp.path() / "out/summary.json"));
  EXPECT_EQ(s.at("runs_listed"), 5);
  EXPECT_EQ(s.at("runs_complete"), 4);
  EXPECT_EQ(s.at("runs").at(2).at("status"), "missing");
  const json& rcp = planner_json(s, "rcp");
  EXPECT_DOUBLE_EQ(rcp.at("reloc").at("localized").at("mean").get<double>(), 12.0);
  EXPECT_NEAR(rcp.at("reloc").at("localized").at("std").get<double>(), std::sqrt(8.0), 1e-12);
  const json& bin0 = rcp.at("reloc").at("histogram").at("bins").at(0);
  EXPECT_DOUBLE_EQ(bin0.at("mean").get<double>(), 3.0);
  EXPECT_NEAR(bin0.at("ci95_high").get<double>(), 3.0 + kT1, 1e-6);
  EXPECT_DOUBLE_EQ(rcp.at("ate").at("translation_rmse_m").at("q1").get<double>(), 0.75);
  EXPECT_NEAR(rcp.at("coverage").at("final_free_area_fraction").at("mean").get<double>(), 0.35,
              1e-12);
  const json& dafp = planner_json(s, "dafp");
  EXPECT_EQ(dafp.at("runs_diverged"), 1);
  EXPECT_EQ(dafp.at("ate").at("excluded_diverged"), 1);
  EXPECT_EQ(dafp.at("reloc").at("runs"), 1);
  EXPECT_DOUBLE_EQ(
      dafp.at("floorplan_localization").at("floorplan_translation_rmse_m").at("mean").get<double>(),
      3.0);
  EXPECT_DOUBLE_EQ(s.at("environments")
                       .at(0)
                       .at("localized_keyframes")
                       .at("mean_edges")
                       .at(0)
                       .at(5)
                       .get<double>(),
                   3.0);
  const std::string localized = read_text(tmp.path() / "out/reloc_localized.csv");
  EXPECT_NE(localized.find("maze,rcp,3,2,0,2,20,12,2.82843,"), std::string::npos) << localized;
  const std::string ate = read_text(tmp.path() / "out/ate.csv");
  EXPECT_NE(ate.find("maze,dafp,1,1,9,9"), std::string::npos) << ate;
  for (const char* f : {"reloc_histogram.csv", "coverage_final.csv", "runs.csv", "ate_boxes.csv",
                        "coverage_curve.csv", "reloc_heatmap.csv", "floorplan_localization.csv"})
    EXPECT_TRUE(fs::exists(tmp.path() / "out" / f)) << f;
  // The built-in maze plan is drawn under the trajectories.
  const std::string html = read_text(tmp.path() / "out/report.html");
  EXPECT_EQ(html.find("plan unavailable"), std::string::npos);
  EXPECT_NE(html.find("fill-rule=\"evenodd\""), std::string::npos);
}

TEST(ReportCli, BadInputExitsTwoWithoutOutput) {
  TempDir tmp("report_cli_bad");
  fs::create_directories(tmp.path() / "empty");
  expect_one_line_error(run_fpx("report empty -o out/report.html", tmp.path()), "not a sweep",
                        "no manifest");
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  write_text(tmp.path() / "broken/manifest.json", "{\"format\": \"fpx-sweep\", ");
  expect_one_line_error(run_fpx("report broken -o out/report.html", tmp.path()), "malformed JSON",
                        "broken manifest");
  write_synthetic_sweep(tmp.path() / "sweep");
  write_text(tmp.path() / "sweep/runs/maze/dafp/seed-2/summary.json", "{\"format\": 3}");
  const CommandResult r = run_fpx("report sweep -o out/report.html", tmp.path());
  expect_one_line_error(r, "format", "bad summary");
  EXPECT_NE(r.err.find("seed-2/summary.json"), std::string::npos) << r.err;
  write_synthetic_sweep(tmp.path() / "sweep");
  write_text(tmp.path() / "sweep/runs/maze/rcp/seed-1/reloc/queries.csv",
             "query,localized,keyframes,edges,inliers,error_m\n0,1,5,abc,3,1\n");
  expect_one_line_error(run_fpx("report sweep -o out/report.html", tmp.path()), "edges",
                        "bad queries.csv");
  EXPECT_FALSE(fs::exists(tmp.path() / "out")) << "no half-written output";
}

TEST(ReportCli, BaselineRatiosWithBootstrapIntervals) {
  TempDir tmp("report_cli_baseline");
  write_synthetic_sweep(tmp.path() / "sweep");
  // Two seeds pair; an interval needs three, so every verdict says so.
  ASSERT_EQ(run_fpx("report sweep -o out/report.html --bootstrap-seed 7", tmp.path()).status, 0);
  const json s = json::parse(read_text(tmp.path() / "out/summary.json"));
  const json& b = s.at("environments").at(0).at("baseline");
  EXPECT_EQ(b.at("planner"), "rcp");
  EXPECT_EQ(b.at("seed"), 7);
  EXPECT_EQ(b.at("resamples"), 10000);
  ASSERT_EQ(b.at("ratios").size(), 4u);
  EXPECT_EQ(b.at("ratios").at(2).at("metric"), "final_free_area");
  EXPECT_EQ(b.at("ratios").at(2).at("pairs"), 2);
  EXPECT_EQ(b.at("ratios").at(2).at("verdict"), "too few seeds");
  // No run covers 90 %: both seeds both ran are left out of the time's ratio.
  EXPECT_EQ(b.at("coverage_fraction"), 0.9);
  EXPECT_EQ(b.at("ratios").at(3).at("metric"), "time_to_free_area");
  EXPECT_EQ(b.at("ratios").at(3).at("pairs"), 0);
  EXPECT_EQ(b.at("ratios").at(3).at("short_of_fraction"), 2);
  const std::string csv = read_text(tmp.path() / "out/baseline_ratios.csv");
  EXPECT_NE(csv.find("maze,rcp,dafp,queries_under_1m,1,,,,0.95,too few seeds"), std::string::npos)
      << csv;
  EXPECT_NE(read_text(tmp.path() / "out/report.html").find("Against rcp"), std::string::npos);
  // 20 %: rcp gets there at 2 s and 1 s, dafp at 1 s on both seeds.
  ASSERT_EQ(run_fpx("report sweep -o fifth/report.html --coverage-fraction 0.2", tmp.path()).status,
            0);
  const json f = json::parse(read_text(tmp.path() / "fifth/summary.json")).at("environments").at(0);
  EXPECT_EQ(f.at("baseline").at("ratios").at(3).at("pairs"), 2);
  EXPECT_EQ(f.at("baseline").at("ratios").at(3).at("short_of_fraction"), 0);
  const json& rcp_time = f.at("planners").at(0).at("coverage").at("time_to_fraction_s");
  EXPECT_EQ(rcp_time.at("n"), 2);
  EXPECT_DOUBLE_EQ(rcp_time.at("mean").get<double>(), 1.5);
  EXPECT_NE(read_text(tmp.path() / "fifth/coverage_final.csv").find("maze,rcp,2,"),
            std::string::npos);
  const CommandResult bad_fraction =
      run_fpx("report sweep -o frac/report.html --coverage-fraction 0", tmp.path());
  EXPECT_EQ(bad_fraction.status, 2);
  EXPECT_NE(bad_fraction.err.find("--coverage-fraction: must be a number in (0, 1], got 0"),
            std::string::npos)
      << bad_fraction.err;
  EXPECT_FALSE(fs::exists(tmp.path() / "frac"));
  // --baseline none: no comparison; a planner not in the sweep is an error.
  ASSERT_EQ(run_fpx("report sweep -o none/report.html --baseline none", tmp.path()).status, 0);
  EXPECT_TRUE(json::parse(read_text(tmp.path() / "none/summary.json"))
                  .at("environments")
                  .at(0)
                  .at("baseline")
                  .is_null());
  expect_one_line_error(run_fpx("report sweep -o bad/report.html --baseline fuel", tmp.path()),
                        "not a planner of the sweep (planners: rcp, dafp)", "unknown baseline");
  EXPECT_FALSE(fs::exists(tmp.path() / "bad"));
}

/// Every <svg>...</svg> of the page parses as XML (python3's xml.etree).
TEST(ReportCli, EverySvgIsWellFormedXml) {
  if (!have("python3")) GTEST_SKIP() << "python3 not installed";
  TempDir tmp("report_cli_xml");
  write_synthetic_sweep(tmp.path() / "sweep");
  ASSERT_EQ(run_fpx("report sweep -o out/report.html", tmp.path()).status, 0);
  write_text(tmp.path() / "check.py",
             "import re, sys, xml.etree.ElementTree as ET\n"
             "page = open(sys.argv[1], encoding='utf-8').read()\n"
             "svgs = re.findall(r'<svg\\b.*?</svg>', page, re.S)\n"
             "for s in svgs: ET.fromstring(s)\n"
             "print(len(svgs))\n");
  const std::string command =
      "cd '" + tmp.path().string() + "' && python3 check.py out/report.html > count.txt 2> err.txt";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(tmp.path() / "err.txt");
  // 2 histograms, heat map, 2 ATE boxes, 2 coverage, 2 maps, 1 floor-plan box plot.
  EXPECT_EQ(std::stoi(read_text(tmp.path() / "count.txt")), 10);
}

/// Opens `page` in headless Chromium; returns the DOM, and the console lines in `console`.
std::string open_in_chromium(const fs::path& page, std::string& console) {
  const fs::path dir = page.parent_path();
  const std::string command =
      "timeout 120 chromium --headless --disable-gpu --no-sandbox --enable-logging=stderr --v=0 "
      "--user-data-dir='" +
      (dir / "chromium-profile").string() + "' --dump-dom 'file://" + page.string() + "' > '" +
      (dir / "dom.html").string() + "' 2> '" + (dir / "chromium.log").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
  std::istringstream log(read_text(dir / "chromium.log"));
  console.clear();
  for (std::string line; std::getline(log, line);)
    if (line.find("CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos)
      console += line + "\n";
  return read_text(dir / "dom.html");
}

TEST(ReportCli, OpensInHeadlessChromiumWithoutConsoleErrors) {
  if (!have("chromium")) GTEST_SKIP() << "chromium not installed (package chromium)";
  TempDir tmp("report_cli_chromium");
  write_synthetic_sweep(tmp.path() / "sweep");
  ASSERT_EQ(run_fpx("report sweep -o out/report.html", tmp.path()).status, 0);
  // The check itself: a page that throws must be caught.
  write_text(tmp.path() / "control/bad.html",
             "<!DOCTYPE html><html><body><script>undefined_function();</script></body></html>");
  std::string console;
  open_in_chromium(tmp.path() / "control/bad.html", console);
  EXPECT_NE(console.find("Uncaught"), std::string::npos) << "the console scan sees nothing";
  const std::string dom = open_in_chromium(tmp.path() / "out/report.html", console);
  EXPECT_TRUE(console.empty()) << console;
  for (const char* id : {"tab-reloc-maze", "fig-reloc-hist-maze", "fig-heatmap-maze",
                         "fig-ate-maze", "fig-coverage-maze", "fig-maps-maze", "fig-floorplan-loc",
                         "tab-runs-missing", "svg-heatmap-maze"})
    EXPECT_NE(dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
}

}  // namespace
}  // namespace fpx::test

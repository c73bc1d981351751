// fpx queries and fpx eval reloc at the command line: a query set and the
// re-localization of a short run's map against it; bad inputs exit 2.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

TEST(RelocCli, QueriesAndTheirRelocalizationInAShortRunsMap) {
  TempDir dir("reloc");
  CommandResult r = run_fpx("queries --env maze -n 6 --seed 3 -o q", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto qs = nlohmann::json::parse(read_text(dir.path() / "q" / "summary.json"));
  EXPECT_EQ(qs["queries"], 6);
  EXPECT_GE(qs["keyframes_per_query"].get<double>(), 8.0);
  const auto q = nlohmann::json::parse(read_text(dir.path() / "q" / "queries.json"));
  EXPECT_EQ(q["format"], "fpx-queries");
  EXPECT_EQ(q["queries"].size(), 6u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "q" / "queries.svg"));

  r = run_fpx("explore --env maze --planner rcp --duration 40s -o run", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_fpx("eval reloc run --queries q -o run/reloc", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(dir.path() / "run" / "reloc" / "reloc.json"));
  EXPECT_EQ(j["format"], "fpx-reloc");
  EXPECT_EQ(j["queries"], 6);
  EXPECT_EQ(j["d_thresh_m"], 5.0);
  EXPECT_EQ(j["match"], "words");  // the realistic default matches by appearance
  EXPECT_LE(j["wrong_place_edges"].get<std::size_t>(), j["wrong_place_fits"].get<std::size_t>());
  std::size_t in_bins = 0;
  for (const auto& c : j["histogram"]["counts"]) in_bins += c.get<std::size_t>();
  EXPECT_EQ(in_bins, j["localized"].get<std::size_t>());
  std::istringstream csv(read_text(dir.path() / "run" / "reloc" / "queries.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "query,localized,keyframes,edges,inliers,error_m");
  std::size_t rows = 0, localized = 0;
  while (std::getline(csv, line)) {
    ++rows;
    localized += line.find(",1,") == line.find(',') ? 1 : 0;
  }
  EXPECT_EQ(rows, 6u);
  EXPECT_EQ(localized, j["localized"].get<std::size_t>());
  // Same inputs, same bytes.
  r = run_fpx("eval reloc run --queries q/queries.json -o again", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir.path() / "again" / "queries.csv"),
            read_text(dir.path() / "run" / "reloc" / "queries.csv"));

  // Bad inputs: one line, exit 2, nothing written.
  std::filesystem::create_directories(dir.path() / "empty");
  expect_one_line_error(run_fpx("eval reloc empty --queries q -o x", dir.path()), "cannot open",
                        "no keyframes.json");
  dir.write("bad.json", "{\"format\": \"fpx-keyframes\", \"keyframes\": [{\"id\": 0}]}");
  expect_one_line_error(run_fpx("eval reloc run --queries bad.json -o x", dir.path()),
                        "not an fpx-queries file", "keyframes for queries");
  r = run_fpx("queries --env warehouse -n 1 -o wq", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  expect_one_line_error(run_fpx("eval reloc run --queries wq -o x", dir.path()),
                        "the queries are of environment 'warehouse'", "other world");
  expect_one_line_error(run_fpx("queries --env maze -n 0 -o x", dir.path()), "at least one",
                        "empty set");
  // A map of another fidelity than the queries': appearance words in one only.
  r = run_fpx("explore --env maze --planner rcp --duration 5s --fidelity ideal -o ideal",
              dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  expect_one_line_error(run_fpx("eval reloc ideal --queries q -o x", dir.path()),
                        "different fidelities", "ideal map, realistic queries");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x"));
}

}  // namespace
}  // namespace fpx::test

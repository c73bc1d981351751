// Every kind of bad input gets one line "fpx: error: <file>: <what>" on
// stderr, exit status 2, and leaves no output (complete or partial) behind.

#include <gtest/gtest.h>
#include <unistd.h>

#include <ostream>
#include <regex>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

// A 4x4 binary PGM: value 254 (free) inside a 0 (occupied) border.
std::string pgm(int w, int h, unsigned char fill, bool border) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      s += char(border && (x == 0 || y == 0 || x == w - 1 || y == h - 1) ? 0 : fill);
  return s;
}

std::string yaml(const std::string& image,
                 const std::string& extra = "occupied_thresh: 0.65\nfree_thresh: 0.196\n") {
  return "image: " + image + "\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n" + extra;
}

struct BadCase {
  const char* name;
  const char* file;  // the input, written to the temp dir (empty: not written)
  std::string content;
  const char* extra_args;
  const char* expect;  // substring of the message
  std::string aux_name = "";
  std::string aux_content = "";
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, OneLineErrorExitTwoNoOutput) {
  const BadCase& c = GetParam();
  TempDir dir(std::string("bad_") + c.name);
  if (!c.content.empty()) dir.write(c.file, c.content);
  if (!c.aux_name.empty()) dir.write(c.aux_name, c.aux_content);
  const CommandResult r = run_fpx(
      std::string("import ") + c.file + " " + c.extra_args + " -o out/plan.json", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  // Exactly one line, in the documented shape, naming a file.
  const std::regex shape("fpx: error: [^:]+: .+\n");
  EXPECT_TRUE(std::regex_match(r.err, shape)) << "stderr: '" << r.err << "'";
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << "stderr: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "plan.json"));
  if (std::filesystem::exists(dir.path() / "out")) {
    EXPECT_TRUE(std::filesystem::is_empty(dir.path() / "out")) << "partial output left behind";
  }
}

const char* kBowTieGeoJson =
    R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
        "geometry": {"type": "Polygon", "coordinates": [[[8.0, 47.0], [8.003, 47.002], [8.003, 47.0],
        [8.0, 47.001], [8.0, 47.0]]]}}]})";
const char* kBowTiePlan =
    R"({"format": "fpx-plan", "version": 1, "free": {"outer": [[0,0],[2,2],[2,0],[0,2]], "holes": []}})";
const char* kTwoLevelImdf =
    R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "feature_type": "level", "id": "L0", "properties": {"ordinal": 0},
         "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 0]]]}},
        {"type": "Feature", "feature_type": "level", "id": "L1", "properties": {"ordinal": 1},
         "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 0]]]}}]})";
const char* kDxfNoWalls =
    "0\nSECTION\n2\nENTITIES\n0\nTEXT\n8\nnotes\n10\n0\n20\n0\n1\nhello\n0\nENDSEC\n0\nEOF\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadCase{"malformed_yaml", "map.yaml", "image: [unclosed\nresolution: 0.1\n", "",
                "malformed YAML"},
        BadCase{"missing_image", "map.yaml", yaml("nothere.pgm"), "", "not found"},
        BadCase{"thresholds_out_of_order", "map.yaml",
                yaml("m.pgm", "occupied_thresh: 0.2\nfree_thresh: 0.6\n"), "", "out of order",
                "m.pgm", pgm(4, 4, 254, true)},
        BadCase{"nan_resolution", "map.yaml",
                "image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\nnegate: 0\n", "", "not finite",
                "m.pgm", pgm(4, 4, 254, true)},
        BadCase{"inf_origin", "map.yaml",
                "image: m.pgm\nresolution: 0.1\norigin: [.inf, 0, 0]\nnegate: 0\n", "",
                "not finite", "m.pgm", pgm(4, 4, 254, true)},
        BadCase{"empty_map", "map.yaml", yaml("m.pgm"), "", "empty", "m.pgm", "P5\n0 0\n255\n"},
        BadCase{"all_occupied", "map.yaml", yaml("m.pgm"), "", "no free cell", "m.pgm",
                pgm(5, 5, 0, true)},
        BadCase{"over_pixel_limit", "map.yaml", yaml("m.pgm"), "--max-pixels 100", "over the limit",
                "m.pgm", pgm(20, 20, 254, true)},
        BadCase{"not_an_image", "m.png", "this is not a png", "--resolution 0.05",
                "not an image fpx reads"},
        BadCase{"truncated_pgm", "m.pgm", pgm(10, 10, 254, true).substr(0, 40), "--resolution 0.05",
                "cannot decode image: Unexpected end of input"},
        BadCase{"truncated_pgm_in_map_yaml", "map.yaml", yaml("m.pgm"), "", "cannot decode",
                "m.pgm", pgm(10, 10, 254, true).substr(0, 40)},
        BadCase{"image_without_resolution", "m.pgm", pgm(4, 4, 254, true), "", "--resolution"},
        BadCase{"dxf_no_walls", "plan.dxf", kDxfNoWalls, "", "no wall"},
        BadCase{"self_intersecting_geojson", "plan.geojson", kBowTieGeoJson, "",
                "self-intersecting"},
        BadCase{"unknown_role_in_rule", "plan.geojson", kBowTieGeoJson, "--role type=wall:solid",
                "unknown role 'solid'"},
        BadCase{"level_not_chosen", "plan.geojson", kTwoLevelImdf, "",
                "2 levels; choose one with --level"},
        BadCase{"no_such_level", "plan.geojson", kTwoLevelImdf, "--level 7", "no such level"},
        BadCase{"unknown_dxf_layer_policy", "plan.dxf", kDxfNoWalls, "--dxf-layers walls",
                "--dxf-layers must be auto or all"},
        BadCase{"self_intersecting_plan", "plan.json", kBowTiePlan, "", "self-intersecting"},
        BadCase{"missing_file", "absent.yaml", "", "", "no such file"},
        BadCase{"malformed_json", "plan.json", "{\"format\": \"fpx-plan\", ", "",
                "malformed JSON"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, HelpOnEveryCommand) {
  TempDir dir("help");
  for (const char* command : {"", "import", "info", "plot", "mesh", "tsp", "route", "coverage",
                              "simulate", "explore", "eval"}) {
    const CommandResult r = run_fpx(std::string(command) + " --help", dir.path());
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
  }
}

TEST(Cli, ImportWritesPlanSvgAndSummaryThatReimport) {
  TempDir dir("import");
  dir.write("m.pgm", pgm(30, 20, 254, true));
  dir.write("map.yaml", yaml("m.pgm"));
  const CommandResult r = run_fpx("import map.yaml -o out", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"plan.json", "plan.svg", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f)) << f;
  // The plan JSON is itself a plan input, and re-imports to the same bytes.
  const CommandResult again = run_fpx("import out/plan.json -o again.json", dir.path());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_text(dir.path() / "again.json"), read_text(dir.path() / "out" / "plan.json"));
  // 28 x 18 free cells at 0.1 m.
  const CommandResult info = run_fpx("info out/plan.json --json", dir.path());
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("\"free_area_m2\": 5.04"), std::string::npos) << info.out;
}

}  // namespace
}  // namespace fpx::test

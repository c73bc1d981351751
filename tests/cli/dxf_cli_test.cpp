// fpx info on the DXF corpus: a plan is summarized with the reader's notes; a
// broken drawing is one line "fpx: error: <file>: <what>" and exit status 2.

#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

std::string corpus(const std::string& name) {
  return std::string(FPX_SOURCE_DIR) + "/tests/data/dxf/" + name;
}

TEST(DxfCli, InfoShowsTheWallLayersAndIgnoredEntities) {
  TempDir dir("dxf_info");
  const CommandResult r = run_fpx("info '" + corpus("aia_office.dxf") + "'", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("note: wall layers by AIA/NCS: A-GLAZ, A-WALL, S-COLS"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("note: ignored: 3 MTEXT, 3 TEXT, 2 DIMENSION"), std::string::npos) << r.out;
}

class DxfCliBroken : public ::testing::TestWithParam<std::string> {};

TEST_P(DxfCliBroken, InfoIsOneLineErrorExitTwo) {
  TempDir dir("dxf_broken_" + GetParam());
  const CommandResult r = run_fpx("info '" + corpus(GetParam() + ".dxf") + "'", dir.path());
  expect_one_line_error(r, "", GetParam());
}

INSTANTIATE_TEST_SUITE_P(Corpus, DxfCliBroken,
                         ::testing::Values("block_cycle", "nan_values", "truncated_mid_group",
                                           "no_room", "no_walls", "not_a_dxf", "binary"));

TEST(DxfCli, HostileGeometryIsNoCrash) {
  // The drawings that once reached CGAL with invalid polygons now import.
  for (const char* name : {"overshoot", "zero_length", "tiny_faces", "pinched_faces",
                           "self_intersecting", "huge_coordinates", "unclosed_hatch"}) {
    TempDir dir(std::string("dxf_hostile_") + name);
    const CommandResult r =
        run_fpx("info '" + corpus(std::string(name) + ".dxf") + "'", dir.path());
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
  }
}

}  // namespace
}  // namespace fpx::test

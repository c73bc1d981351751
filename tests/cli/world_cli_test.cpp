// fpx mesh --world: the true world, and one-line errors for a world that
// does not fit its plan.

#include <gtest/gtest.h>

#include <ostream>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

// A 10 m x 8 m room (0.1 m pixels, 2-pixel walls) as a map_server map.
void write_room(const TempDir& dir, const std::string& name, const std::string& origin) {
  std::string pgm = "P5\n100 80\n255\n";
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 100; ++x) pgm += char(x < 2 || y < 2 || x >= 98 || y >= 78 ? 0 : 254);
  dir.write(name + ".pgm", pgm);
  dir.write(name + ".yaml", "image: " + name + ".pgm\nresolution: 0.1\norigin: " + origin +
                                "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

const char* kHead = "plan: room.yaml\nstart: {position: [2.0, 4.0, 1.0]}\n";

TEST(MeshCli, WorldWritesTheTrueWorldAndWithoutItThePlan) {
  TempDir dir("mesh_world");
  const CommandResult plan = run_fpx("mesh maze -o plan.obj", dir.path());
  ASSERT_EQ(plan.status, 0) << plan.err;
  const CommandResult world = run_fpx("mesh maze --world --world-seed 2 -o world.ply", dir.path());
  ASSERT_EQ(world.status, 0) << world.err;
  const CommandResult again = run_fpx("mesh maze --world --world-seed 2 -o again.ply", dir.path());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_text(dir.path() / "world.ply"), read_text(dir.path() / "again.ply"));
  EXPECT_NE(plan.out, world.out);  // other vertex and triangle counts
  const CommandResult office = run_fpx("mesh office --world -o office.obj", dir.path());
  EXPECT_EQ(office.status, 0) << office.err;
}

struct BadWorldCase {
  const char* name;
  std::string yaml;
  const char* expect;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const BadWorldCase& c, std::ostream* os) { *os << c.name; }

class BadWorldCli : public ::testing::TestWithParam<BadWorldCase> {};

TEST_P(BadWorldCli, OneLineErrorExitTwoNoOutput) {
  TempDir dir(std::string("bad_world_") + GetParam().name);
  write_room(dir, "room", "[0.0, 0.0, 0.0]");
  write_room(dir, "elsewhere", "[300.0, 0.0, 0.0]");
  dir.write("broken.ply", "PLY?\n");
  dir.write("away.obj", "v 50 50 0\nv 60 50 0\nv 60 60 0\nf 1 2 3\n");
  dir.write("BAD.yaml", kHead + GetParam().yaml);
  const CommandResult r = run_fpx("mesh BAD.yaml --world -o x.obj", dir.path());
  expect_one_line_error(r, GetParam().expect, GetParam().name);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.obj"));
}

INSTANTIATE_TEST_SUITE_P(
    MeshCli, BadWorldCli,
    ::testing::Values(BadWorldCase{"mesh_without_start", "world: {mesh: away.obj}\n",
                                   "world mesh does not contain the start (2, 4, 1)"},
                      BadWorldCase{"plan_in_another_frame", "world: {plan: elsewhere.yaml}\n",
                                   "world plan does not overlap the plan (another frame?)"},
                      BadWorldCase{"unknown_world_key", "world: {plan: room.yaml, height: 1}\n",
                                   "unknown key 'height'"},
                      BadWorldCase{"unknown_as_built_key", "world: {as_built: {clutter: 1}}\n",
                                   "unknown key 'clutter'"},
                      BadWorldCase{"malformed_mesh", "world: {mesh: broken.ply}\n",
                                   "not a PLY file"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fpx::test

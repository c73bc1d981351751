// The true world of an environment: a second (furnished) plan whose extra
// occupied area becomes obstacles, a mesh that must contain the start, the
// world: section's key checks, and seeded as-built worlds.

#include "fpx/floorplan/true_world.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "temp_path.hpp"

namespace fpx::floorplan {
namespace {

constexpr int kW = 100, kH = 80;  // pixels of 0.1 m

using Occupied = std::function<bool(int x, int y)>;  // x right, y up from the lower left

class Dir {
 public:
  explicit Dir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("fpx_true_world_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~Dir() { std::filesystem::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }
  void map(const std::string& name, const Occupied& occupied, const std::string& origin) const {
    std::string pgm = "P5\n" + std::to_string(kW) + " " + std::to_string(kH) + "\n255\n";
    for (int row = 0; row < kH; ++row)
      for (int x = 0; x < kW; ++x) pgm += char(occupied(x, kH - 1 - row) ? 0 : 254);
    write(name + ".pgm", pgm);
    write(name + ".yaml", "image: " + name + ".pgm\nresolution: 0.1\norigin: " + origin +
                              "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  }

 private:
  std::filesystem::path path_;
};

bool border(int x, int y) { return x < 2 || y < 2 || x >= kW - 2 || y >= kH - 2; }
bool in(int x, int y, int x0, int x1, int y0, int y1) {
  return x >= x0 && x < x1 && y >= y0 && y < y1;
}
// A block against the south wall, a free-standing one and a ring around free space.
bool furniture(int x, int y) {
  return in(x, y, 10, 20, 2, 7) || in(x, y, 40, 60, 30, 40) ||
         (in(x, y, 70, 90, 50, 70) && !in(x, y, 75, 85, 55, 65));
}

const std::string kEnvHead =
    "plan: plan.yaml\nstart: {position: [1.0, 4.0, 1.0]}\nwall_height_m: 3.0\n";

TEST(WorldPlan, ObstaclesAreTheDifferenceAreaOfTheTwoRasters) {
  const Dir dir("difference");
  dir.map("plan", border, "[0.0, 0.0, 0.0]");
  dir.map(
      "world", [](int x, int y) { return border(x, y) || furniture(x, y); }, "[0.0, 0.0, 0.0]");
  const auto env = import_environment(
      dir.write("env.yaml", kEnvHead + "world: {plan: world.yaml, obstacle_height_m: 0.8}\n"));
  int cells = 0;  // free in the plan, occupied in the world
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) cells += !border(x, y) && furniture(x, y);
  const TrueWorldModel world = build_true_world(env, 0);
  ASSERT_TRUE(world.plan);
  EXPECT_FALSE(world.is_plan);
  double area = 0.0;
  for (const auto& o : world.plan->obstacles) {
    EXPECT_EQ(o.label, "world-plan");
    EXPECT_EQ(o.height_m, 0.8);
    area += std::abs(geometry::signed_area(o.footprint));
  }
  EXPECT_NEAR(area, cells * 0.01, 1e-9);
  EXPECT_GE(world.plan->obstacles.size(), 4u);  // the ring is cut into hole-free pieces
  // Walls stay the plan's: the free region is unchanged.
  EXPECT_EQ(world.plan->free.outer.points, env.plan.free.outer.points);
  // The obstacles' top caps in the mesh cover the same area.
  double caps = 0.0;
  for (std::size_t i = 0; i < world.mesh.triangles.size(); ++i) {
    if (world.mesh.surface[i] != geometry::TriangleMesh::kObstacle) continue;
    const auto& t = world.mesh.triangles[i];
    const Eigen::Vector3d n = (world.mesh.vertices[t[1]] - world.mesh.vertices[t[0]])
                                  .cross(world.mesh.vertices[t[2]] - world.mesh.vertices[t[0]]);
    if (n.z() > 0.0) caps += 0.5 * n.norm();
  }
  EXPECT_NEAR(caps, cells * 0.01, 1e-9);
  // Without the world section the world is the plan.
  EXPECT_TRUE(build_true_world(env, 0, false).is_plan);
}

TEST(WorldPlan, InAnotherFrameIsAnInputError) {
  const Dir dir("frame");
  dir.map("plan", border, "[0.0, 0.0, 0.0]");
  dir.map("world", border, "[500.0, 500.0, 0.0]");
  const auto env =
      import_environment(dir.write("env.yaml", kEnvHead + "world: {plan: world.yaml}\n"));
  try {
    build_true_world(env, 0);
    FAIL() << "accepted";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world plan does not overlap the plan (another frame?)"),
              std::string::npos);
    EXPECT_NE(e.file().find("world.yaml"), std::string::npos) << e.file();
  }
}

std::string box_obj(double x0, double y0, double x1, double y1) {
  std::ostringstream s;
  for (double z : {0.0, 3.0})
    s << "v " << x0 << ' ' << y0 << ' ' << z << "\nv " << x1 << ' ' << y0 << ' ' << z << "\nv "
      << x1 << ' ' << y1 << ' ' << z << "\nv " << x0 << ' ' << y1 << ' ' << z << '\n';
  s << "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";
  return s.str();
}

TEST(WorldMesh, MustContainTheStart) {
  const Dir dir("mesh");
  dir.map("plan", border, "[0.0, 0.0, 0.0]");
  dir.write("room.obj", box_obj(0, 0, 10, 8));
  dir.write("away.obj", box_obj(20, 0, 30, 8));
  const auto good =
      import_environment(dir.write("good.yaml", kEnvHead + "world: {mesh: room.obj}\n"));
  const TrueWorldModel world = build_true_world(good, 0);
  EXPECT_EQ(world.mesh.triangles.size(), 12u);
  EXPECT_FALSE(world.plan);
  EXPECT_EQ(world.mesh.texture[0], good.environment.world.wall_texture);
  const auto bad =
      import_environment(dir.write("bad.yaml", kEnvHead + "world: {mesh: away.obj}\n"));
  try {
    build_true_world(bad, 0);
    FAIL() << "accepted";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world mesh does not contain the start (1, 4, 1)"),
              std::string::npos)
        << e.what();
  }
}

struct BadWorld {
  const char* name;
  const char* section;
  std::vector<const char*> expect;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const BadWorld& c, std::ostream* os) { *os << c.name; }

class BadWorldSection : public ::testing::TestWithParam<BadWorld> {};

TEST_P(BadWorldSection, IsAnInputErrorNamingTheKey) {
  const Dir dir(GetParam().name);
  const std::string path = dir.write("env.yaml", kEnvHead + GetParam().section + "\n");
  try {
    read_environment(path);
    FAIL() << "accepted";
  } catch (const geometry::InputError& e) {
    for (const char* expect : GetParam().expect)
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Environment, BadWorldSection,
    ::testing::Values(
        BadWorld{"unknown_world_key",
                 "world: {plan: w.yaml, heigth: 1}",
                 {"world: unknown key 'heigth'", "as_built", "mesh", "obstacle_height_m"}},
        BadWorld{"two_sources",
                 "world: {plan: w.yaml, as_built: {}}",
                 {"exactly one of plan, mesh, as_built"}},
        BadWorld{"no_source", "world: {obstacle_height_m: 1}", {"exactly one of plan, mesh"}},
        BadWorld{"unknown_as_built_key",
                 "world: {as_built: {clutter_densty: 0.1}}",
                 {"unknown key 'clutter_densty'", "clutter_density_per_m2", "wall_offset_sigma_m"}},
        BadWorld{"negative_passage",
                 "world: {as_built: {clutter_passage_m: -1}}",
                 {"'clutter_passage_m'"}},
        BadWorld{"size_out_of_order",
                 "world: {as_built: {clutter_size_m: [1.0, 0.5]}}",
                 {"'clutter_size_m'"}},
        BadWorld{"probability_above_one",
                 "world: {as_built: {missing_partition_probability: 1.5}}",
                 {"'missing_partition_probability'"}},
        BadWorld{"height_without_plan",
                 "world: {mesh: m.obj, obstacle_height_m: 1}",
                 {"go with plan only"}},
        BadWorld{"zero_obstacle_height",
                 "world: {plan: w.yaml, obstacle_height_m: 0}",
                 {"'obstacle_height_m'"}},
        BadWorld{"not_a_mapping", "world: furnished.yaml", {"world: expected a mapping"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(AsBuiltWorld, SameSeedSameMeshBytes) {
  const EnvironmentPlan env = import_environment("maze");
  ASSERT_TRUE(env.environment.true_world);
  const auto bytes = [&](std::uint64_t seed) {
    const auto path = fpx::test::temp_path("true_world_seed.ply");
    write_ply(build_true_world(env, seed).mesh, path.string());
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(3), bytes(3));
  EXPECT_NE(bytes(3), bytes(4));
}

TEST(OfficeEnvironment, FurnishedWorldOverTheEmptyPlanStartFreeInBoth) {
  const EnvironmentPlan env = import_environment("office");
  const geometry::Point2 s = start_pose(env.environment, env.plan).position.head<2>();
  EXPECT_TRUE(geometry::contains(env.plan.free, s));
  const TrueWorldModel world = build_true_world(env, 0);  // throws if the start is not free
  ASSERT_TRUE(world.plan);
  EXPECT_GE(world.plan->obstacles.size(), 20u);  // desks, cabinets, tables
  EXPECT_EQ(env.environment.world.wall_texture, geometry::TextureClass::kTextured);
  const auto box = geometry::bounding_box(env.plan.free);
  EXPECT_NEAR(box.sizes().x(), 29.6, 0.11);
  EXPECT_NEAR(box.sizes().y(), 19.6, 0.11);
}

}  // namespace
}  // namespace fpx::floorplan

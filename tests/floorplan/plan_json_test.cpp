#include "fpx/floorplan/plan_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fpx/geometry/input_error.hpp"
#include "temp_path.hpp"

namespace fpx::floorplan {
namespace {

Plan sample_plan() {
  Plan plan;
  plan.free.outer.points = {
      {0.1, 0.2}, {10.0 / 3.0, 0.2}, {10.0 / 3.0, 7.123456789012345}, {0.1, 7.0}};
  plan.free.holes.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}});
  plan.other_regions.push_back({{{{20, 20}, {21, 20}, {21, 21}}}, {}});
  plan.obstacles.push_back({{{{2.5, 3}, {3, 3}, {3, 4}, {2.5, 4}}}, 5.5, "shelf"});
  plan.rooms.push_back({"kitchen", {0, 0}, {2, 2}, {}});
  plan.rooms.push_back({"hall", {0, 0}, {1, 1}, geometry::Ring{{{0, 0}, {1, 0}, {0, 1}}}});
  plan.start = geometry::Point2(0.5, 0.5);
  plan.source = {"ros", "maps/x.yaml", 0.05, {"note a"}};
  return plan;
}

TEST(PlanJson, RoundTripsExactly) {
  const Plan plan = sample_plan();
  const std::string text = plan_to_json(plan);
  const Plan back = plan_from_json(text, "mem");
  EXPECT_EQ(plan_to_json(back), text);
  EXPECT_EQ(back.free.outer.points[2], plan.free.outer.points[2]);  // bit-exact doubles
  EXPECT_EQ(back.obstacles[0].height_m, 5.5);
  EXPECT_EQ(back.rooms[0].label, "kitchen");
  EXPECT_TRUE(back.rooms[0].outline.points.empty());
  ASSERT_EQ(back.rooms[1].outline.points.size(), 3u);
  EXPECT_EQ(back.rooms[1].outline.points[1], geometry::Point2(1, 0));
  EXPECT_EQ(*back.start, *plan.start);
}

TEST(PlanJson, RejectsWrongVersionAndFormat) {
  std::string text = plan_to_json(sample_plan());
  std::string v2 = text;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  EXPECT_THROW(plan_from_json(v2, "f"), geometry::InputError);
  EXPECT_THROW(plan_from_json("{\"format\": \"other\"}", "f"), geometry::InputError);
  EXPECT_THROW(plan_from_json("{not json", "f"), geometry::InputError);
}

TEST(PlanJson, RejectsSelfIntersectingPolygon) {
  Plan plan = sample_plan();
  plan.free.outer.points = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};  // a bow tie
  plan.free.holes.clear();
  try {
    plan_from_json(plan_to_json(plan), "bowtie.json");
    FAIL() << "accepted a self-intersecting polygon";
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), "bowtie.json");
    EXPECT_NE(std::string(e.what()).find("self-intersecting"), std::string::npos) << e.what();
  }
}

TEST(PlanJson, WriteIsAtomic) {
  const auto dir = fpx::test::temp_path("plan_json_test");
  std::filesystem::create_directories(dir);
  const auto path = (dir / "plan.json").string();
  write_plan_file(sample_plan(), path);
  EXPECT_EQ(plan_to_json(read_plan_file(path)), plan_to_json(sample_plan()));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "plan.json") << "left behind: " << entry.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fpx::floorplan

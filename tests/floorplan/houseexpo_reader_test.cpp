// HouseExpo reader: the real dataset file against an independent shoelace and
// its own bbox, plus one test per error.

#include "fpx/floorplan/houseexpo_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fpx/geometry/input_error.hpp"
#include "test_data.hpp"

namespace fpx::floorplan {
namespace {

namespace fs = std::filesystem;
using geometry::Point2;

fs::path write_fixture(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / (std::string("fpx_houseexpo_") +
                                                    info->test_suite_name() + "_" + info->name());
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_error(const std::string& text) {
  const fs::path path = write_fixture("bad.json", text);
  try {
    read_houseexpo(path.string());
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(HouseExpoReader, RealFileAreaBboxAndRooms) {
  FPX_REQUIRE_DATA("maps/houseexpo");
  const fs::path path = fpx::test::data_dir() / "maps/houseexpo/house_expo_room_0000.json";
  const VectorInput in = read_houseexpo(path.string());

  // Independent truth straight from the JSON: shoelace over "verts" as listed.
  std::ifstream file(path);
  const nlohmann::json j = nlohmann::json::parse(file);
  const auto& v = j["verts"];
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    twice += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
  }
  EXPECT_LT(twice, 0.0);  // the dataset lists its vertices clockwise

  ASSERT_EQ(in.free_areas.size(), 1u);
  const geometry::Ring& ring = in.free_areas[0];
  EXPECT_EQ(ring.points.size(), v.size());
  EXPECT_NEAR(geometry::signed_area(ring), -0.5 * twice, 1e-9);  // same area, now CCW
  EXPECT_GT(geometry::signed_area(ring), 50.0);

  Eigen::AlignedBox2d box;
  for (const Point2& p : ring.points) box.extend(p);
  EXPECT_DOUBLE_EQ(box.min().x(), j["bbox"]["min"][0].get<double>());
  EXPECT_DOUBLE_EQ(box.min().y(), j["bbox"]["min"][1].get<double>());
  EXPECT_DOUBLE_EQ(box.max().x(), j["bbox"]["max"][0].get<double>());
  EXPECT_DOUBLE_EQ(box.max().y(), j["bbox"]["max"][1].get<double>());

  std::size_t boxes = 0;
  for (const auto& [label, list] : j["room_category"].items()) boxes += list.size();
  ASSERT_EQ(in.rooms.size(), boxes);
  const auto bedroom = std::find_if(in.rooms.begin(), in.rooms.end(),
                                    [](const LabelledBox& b) { return b.label == "Bedroom"; });
  ASSERT_NE(bedroom, in.rooms.end());
  EXPECT_DOUBLE_EQ(bedroom->min.x(), j["room_category"]["Bedroom"][0][0].get<double>());
  EXPECT_DOUBLE_EQ(bedroom->max.y(), j["room_category"]["Bedroom"][0][3].get<double>());
  EXPECT_NE(in.units_note.find(j["id"].get<std::string>()), std::string::npos);
}

TEST(HouseExpoReader, EmptyRectangle) {
  FPX_REQUIRE_DATA("maps/houseexpo");
  const VectorInput in =
      read_houseexpo((fpx::test::data_dir() / "maps/houseexpo/HouseExpo_empty.json").string());
  ASSERT_EQ(in.free_areas.size(), 1u);
  EXPECT_NEAR(geometry::signed_area(in.free_areas[0]), 5.2 * 3.5, 1e-12);
  ASSERT_EQ(in.rooms.size(), 1u);
  EXPECT_EQ(in.rooms[0].label, "indoor");
}

TEST(HouseExpoReader, ExplicitlyClosedPolygonAndMinimalFile) {
  const VectorInput in = read_houseexpo(
      write_fixture("tri.json", R"({"verts": [[0, 0], [0, 2], [3, 0], [0, 0]]})").string());
  ASSERT_EQ(in.free_areas[0].points.size(), 3u);
  EXPECT_NEAR(geometry::signed_area(in.free_areas[0]), 3.0, 1e-12);
  EXPECT_TRUE(in.rooms.empty());
}

// ---- errors ----

TEST(HouseExpoReaderErrors, UnreadableFile) {
  EXPECT_THROW(read_houseexpo("/nonexistent/house.json"), geometry::InputError);
}

TEST(HouseExpoReaderErrors, MalformedJson) {
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, 0])").find("malformed JSON"), std::string::npos);
}

TEST(HouseExpoReaderErrors, MissingVerts) {
  EXPECT_NE(read_error(R"({"bbox": {"min": [0, 0], "max": [1, 1]}})").find("missing \"verts\""),
            std::string::npos);
  EXPECT_NE(read_error("[1, 2, 3]").find("verts"), std::string::npos);
}

TEST(HouseExpoReaderErrors, FewerThanThreeVertices) {
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, 0]]})").find("at least 3"), std::string::npos);
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, 0], [1, 0], [0, 0]]})").find("at least 3"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"verts": []})").find("at least 3"), std::string::npos);
}

TEST(HouseExpoReaderErrors, NanAndOverflow) {
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, NaN], [1, 1]]})").find("malformed JSON"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, 1e999], [1, 1]]})").find("malformed JSON"),
            std::string::npos);
}

TEST(HouseExpoReaderErrors, NonNumeric) {
  const std::string what = read_error(R"({"verts": [[0, 0], [1, "0"], [1, 1]]})");
  EXPECT_NE(what.find("verts[1][1]"), std::string::npos) << what;
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1], [1, 1]]})").find("expected [x, y]"),
            std::string::npos);
  EXPECT_NE(
      read_error(
          R"({"verts": [[0, 0], [1, 0], [1, 1]], "room_category": {"Kitchen": [[0, 0, "1", 1]]}})")
          .find("room_category.Kitchen[0][2]"),
      std::string::npos);
  EXPECT_NE(
      read_error(R"({"verts": [[0, 0], [1, 0], [1, 1]], "bbox": {"min": [0, 0]}})").find("bbox"),
      std::string::npos);
}

TEST(HouseExpoReaderErrors, ZeroArea) {
  EXPECT_NE(read_error(R"({"verts": [[0, 0], [1, 0], [2, 0]]})").find("zero area"),
            std::string::npos);
}

}  // namespace
}  // namespace fpx::floorplan

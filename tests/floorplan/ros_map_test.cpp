// Golden tests against map_server's own test maps and expected grids
// (../shared/data/maps/ros1_map_server_tests, nav2_tests).

#include "fpx/floorplan/ros_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "fpx/floorplan/image_probe.hpp"
#include "fpx/geometry/input_error.hpp"
#include "test_data.hpp"

namespace fpx::floorplan {
namespace {

// Parses the first `const char <name>[] = { ... };` array of a test_constants file.
std::vector<int> expected_grid(const std::filesystem::path& file,
                               const std::string& name_in_namespace = "") {
  std::ifstream in(file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (!name_in_namespace.empty()) text = text.substr(text.find("namespace " + name_in_namespace));
  const std::size_t start = text.find("g_valid_image_content[] = {");
  const std::size_t end = text.find("};", start);
  std::string body = text.substr(start + 27, end - start - 27);
  std::vector<int> values;
  std::regex number("-?[0-9]+");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), number);
       it != std::sregex_iterator(); ++it)
    values.push_back(std::stoi(it->str()));
  return values;
}

std::vector<int> grid_values(const OccupancyGrid& grid) {
  return {grid.data.begin(), grid.data.end()};
}

TEST(RosMap, Ros1TestmapPngMatchesGoldenGrid) {
  FPX_REQUIRE_DATA("maps/ros1_map_server_tests");
  const auto dir = test::data_dir() / "maps/ros1_map_server_tests";
  const OccupancyGrid grid = load_ros_map((dir / "testmap.yaml").string());
  EXPECT_EQ(grid.width, 10);
  EXPECT_EQ(grid.height, 10);
  EXPECT_DOUBLE_EQ(grid.resolution_m, 0.1);
  EXPECT_EQ(grid.origin, Eigen::Vector3d(2.0, 3.0, 1.0));
  EXPECT_EQ(grid_values(grid), expected_grid(dir / "test_constants.cpp.ref"));
}

TEST(RosMap, Ros1TestmapBmpMatchesGoldenGrid) {
  FPX_REQUIRE_DATA("maps/ros1_map_server_tests");
  const auto dir = test::data_dir() / "maps/ros1_map_server_tests";
  MapMetadata m = read_map_yaml((dir / "testmap.yaml").string());
  const OccupancyGrid grid = load_map_image((dir / "testmap.bmp").string(), m);
  EXPECT_EQ(grid_values(grid), expected_grid(dir / "test_constants.cpp.ref"));
}

TEST(RosMap, Ros1Testmap2NegateMatchesGoldenGrid) {
  FPX_REQUIRE_DATA("maps/ros1_map_server_tests");
  const auto dir = test::data_dir() / "maps/ros1_map_server_tests";
  const MapMetadata m = read_map_yaml((dir / "testmap2.yaml").string());
  EXPECT_TRUE(m.negate);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.5);
  const OccupancyGrid grid = load_ros_map((dir / "testmap2.yaml").string());
  EXPECT_EQ(grid.width, 12);
  EXPECT_EQ(grid_values(grid), expected_grid(dir / "test_constants.cpp.ref", "tmap2"));
  EXPECT_EQ(grid.origin, Eigen::Vector3d(-2.0, -3.0, -1.0));
}

TEST(RosMap, Nav2TestmapPgmAndPngMatchGoldenGrid) {
  FPX_REQUIRE_DATA("maps/nav2_tests");
  const auto dir = test::data_dir() / "maps/nav2_tests";
  const std::vector<int> expected = expected_grid(dir / "test_constants.cpp.ref");
  const OccupancyGrid grid = load_ros_map((dir / "testmap.yaml").string());
  EXPECT_EQ(grid_values(grid), expected);
  const MapMetadata m = read_map_yaml((dir / "testmap.yaml").string());
  EXPECT_EQ(m.mode, MapMode::kTrinary);
  EXPECT_EQ(grid_values(load_map_image((dir / "testmap.pgm").string(), m)), expected);
}

// spectrum.png holds every gray value; count the classes each mode produces
// and compare with hand counts from the thresholds.
class Spectrum : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(test::data_dir() / "maps/ros1_map_server_tests/spectrum.png"))
      GTEST_SKIP() << "shared test data not found (set FPX_DATA_DIR)";
    path_ = (test::data_dir() / "maps/ros1_map_server_tests/spectrum.png").string();
  }
  std::string path_;
};

TEST_F(Spectrum, TrinaryCountsFollowThresholds) {
  MapMetadata m;  // occupied 0.65, free 0.196
  const OccupancyGrid grid = load_map_image(path_, m);
  const std::size_t per_gray = grid.data.size() / 256;
  ASSERT_EQ(per_gray * 256, grid.data.size()) << "spectrum should hold each gray equally often";
  // p = (255 - g) / 255. Occupied: p > 0.65 <=> g < 89.25 -> g = 0..89 (90 grays).
  // Free: p < 0.196 <=> g > 205.02 -> g = 206..255 (50 grays). The rest, 116 grays, unknown.
  EXPECT_EQ(grid.count(OccupancyGrid::kOccupied), 90 * per_gray);
  EXPECT_EQ(grid.count(OccupancyGrid::kFree), 50 * per_gray);
  EXPECT_EQ(grid.count(OccupancyGrid::kUnknown), 116 * per_gray);
}

TEST_F(Spectrum, FreeThreshQuarterMakesMapSaver205Free) {
  MapMetadata m;
  m.free_thresh = 0.25;  // as nav2_bringup's depot.yaml
  const OccupancyGrid grid = load_map_image(path_, m);
  const std::size_t per_gray = grid.data.size() / 256;
  // Free: p < 0.25 <=> g > 191.25 -> g = 192..255 (64 grays), 205 among them.
  EXPECT_EQ(grid.count(OccupancyGrid::kFree), 64 * per_gray);
}

TEST_F(Spectrum, NegateSwapsTheClasses) {
  MapMetadata m;
  m.negate = true;
  const OccupancyGrid grid = load_map_image(path_, m);
  const std::size_t per_gray = grid.data.size() / 256;
  // p = g / 255. Occupied: g > 165.75 -> 166..255 (90). Free: g < 49.98 -> 0..49 (50).
  EXPECT_EQ(grid.count(OccupancyGrid::kOccupied), 90 * per_gray);
  EXPECT_EQ(grid.count(OccupancyGrid::kFree), 50 * per_gray);
}

TEST_F(Spectrum, ScaleModeScalesInBetweenValues) {
  MapMetadata m;
  m.mode = MapMode::kScale;
  const OccupancyGrid grid = load_map_image(path_, m);
  const std::size_t per_gray = grid.data.size() / 256;
  EXPECT_EQ(grid.count(OccupancyGrid::kUnknown), 0u);  // opaque image: nothing unknown
  // Occupied g = 0..89, free g = 206..255; each gray in between maps to
  // rint((p - 0.196) / (0.65 - 0.196) * 100) (g = 205 rounds to 0, i.e. free).
  std::vector<std::size_t> expected(101, 0);
  expected[100] += 90 * per_gray;
  expected[0] += 50 * per_gray;
  for (int g = 90; g <= 205; ++g) {
    const double p = (255.0 - g) / 255.0;
    expected[std::size_t(std::rint((p - 0.196) / (0.65 - 0.196) * 100.0))] += per_gray;
  }
  for (int v = 0; v <= 100; ++v)
    EXPECT_EQ(grid.count(std::int8_t(v)), expected[std::size_t(v)]) << "value " << v;
}

TEST_F(Spectrum, RawModeKeepsGrayValuesUpTo100) {
  MapMetadata m;
  m.mode = MapMode::kRaw;
  const OccupancyGrid grid = load_map_image(path_, m);
  const std::size_t per_gray = grid.data.size() / 256;
  for (int v = 0; v <= 100; ++v) EXPECT_EQ(grid.count(std::int8_t(v)), per_gray) << "value " << v;
  EXPECT_EQ(grid.count(OccupancyGrid::kUnknown), 155 * per_gray);
}

TEST(RosMap, OriginPlacesTheLowerLeftCorner) {
  OccupancyGrid grid;
  grid.width = 4;
  grid.height = 2;
  grid.resolution_m = 0.5;
  grid.origin = {1.0, 2.0, M_PI / 2};
  // Rotated by 90 degrees: +u (x cells) goes along +y in the world.
  const Eigen::Vector2d p = grid.corner_to_world(2.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  EXPECT_EQ(grid.world_to_cell(grid.cell_center(3, 1)), Eigen::Vector2i(3, 1));
}

TEST(RosMap, ResolvesImageRelativeToYaml) {
  EXPECT_EQ(resolve_image_path("/a/b/map.yaml", "img/m.pgm"), "/a/b/img/m.pgm");
  EXPECT_EQ(resolve_image_path("/a/b/map.yaml", "/abs/m.pgm"), "/abs/m.pgm");
}

// Bytes at offset 128 that spell "DICM" make OpenCV try its DICOM decoder, whose
// library (GDCM) aborts on bad input: only the formats fpx reads reach the decoder.
TEST(RosMap, OnlyKnownImageFormatsReachTheDecoder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string dicom = (dir / "fpx_dicom_like.pgm").string();
  {
    std::string bytes(128, 'x');
    bytes += "DICM";
    bytes += std::string(64, '\0');
    std::ofstream(dicom, std::ios::binary) << bytes;
  }
  MapMetadata metadata;
  metadata.resolution_m = 0.05;
  try {
    load_map_image(dicom, metadata);
    FAIL() << "accepted a file that is no image fpx reads";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not an image fpx reads"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dicom);
  // A Netpbm signature needs whitespace after P1..P6 (OpenCV's check).
  const std::string netpbm = (dir / "fpx_netpbm.pgm").string();
  std::ofstream(netpbm, std::ios::binary) << std::string("P5\n2 1\n255\n\x00\xff", 13);
  EXPECT_EQ(sniff_image_format(netpbm), ImageFormat::kNetpbm);
  const OccupancyGrid grid = load_map_image(netpbm, metadata);
  EXPECT_EQ(grid.width, 2);
  std::ofstream(netpbm, std::ios::binary) << std::string("P5#\n2 1\n255\n\x00\xff", 14);
  EXPECT_FALSE(sniff_image_format(netpbm));
  std::filesystem::remove(netpbm);
}

}  // namespace
}  // namespace fpx::floorplan

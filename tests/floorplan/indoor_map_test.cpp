// Indoor-map GeoJSON: WRLD, IMDF and OSM features get their roles; multi-level
// files need a level; the real WRLD floors import with walls as obstacles and
// doors as openings, checked against an independent raster of the same features.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fpx/floorplan/feature_role.hpp"
#include "fpx/floorplan/geojson_reader.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/svg.hpp"
#include "temp_path.hpp"
#include "test_data.hpp"

namespace fpx::floorplan {
namespace {

using geometry::Point2;
using nlohmann::json;

json box(double x0, double y0, double x1, double y1) {
  return {{"type", "Polygon"},
          {"coordinates", {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}}}};
}

json feature(json properties, json geometry) {
  return {{"type", "Feature"}, {"properties", properties}, {"geometry", geometry}};
}

VectorInput parse(const json& features, GeoJsonConfig config = {}) {
  config.coordinates = GeoJsonCoordinates::metric;
  const json doc = {{"type", "FeatureCollection"}, {"features", features}};
  return parse_geojson(doc.dump(), "mem.geojson", config);
}

double free_area(const VectorInput& in) {
  double a = 0.0;
  for (const auto& r : vector_free_regions(in, {}, "mem")) a += geometry::area(r);
  return a;
}

std::string error_of(const json& features, GeoJsonConfig config = {}) {
  try {
    parse(features, config);
  } catch (const geometry::InputError& e) {
    return e.what();
  }
  return "no error";
}

// Two rooms of a 10 m x 10 m floor split by a 0.2 m wall at x = 5 with a door.
json wrld_floor(bool with_door) {
  json f = json::array({feature({{"type", "building_outline"}}, box(0, 0, 10, 10)),
                        feature({{"type", "room"}, {"name", "West"}}, box(0, 0, 5, 10)),
                        feature({{"type", "wall"}}, box(4.9, 0, 5.1, 10)),
                        feature({{"type", "stairs"}}, box(8, 8, 10, 10))});
  if (with_door) f.push_back(feature({{"type", "door"}}, box(4.8, 4, 5.2, 5)));
  return f;
}

TEST(IndoorMap, WrldWallsAndStairsAreCutAndDoorsOpen) {
  const VectorInput in = parse(wrld_floor(true));
  EXPECT_EQ(in.free_areas.size(), 1u);  // the outline; the room only labels
  ASSERT_EQ(in.rooms.size(), 1u);
  EXPECT_EQ(in.rooms[0].label, "West");
  EXPECT_EQ(in.rooms[0].outline.points.size(), 4u);
  EXPECT_EQ(in.solids.size(), 2u);
  EXPECT_EQ(in.openings.size(), 1u);
  const auto regions = vector_free_regions(in, {}, "mem");
  ASSERT_EQ(regions.size(), 1u);  // the door joins the two rooms
  // 100 - wall 0.2 x 10 - stairs 4 + door 0.2 x 1, up to the 1e-4 m feature tolerance.
  EXPECT_NEAR(geometry::area(regions[0]), 100.0 - 2.0 - 4.0 + 0.2, 0.01);
  EXPECT_NE(in.warnings.front().find("type=wall (WRLD) -> obstacle 1"), std::string::npos)
      << in.warnings.front();
}

TEST(IndoorMap, WrldWithoutDoorGivesTwoRegions) {
  const auto regions = vector_free_regions(parse(wrld_floor(false)), {}, "mem");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_NEAR(geometry::area(regions[0]) + geometry::area(regions[1]), 94.0, 0.01);
}

TEST(IndoorMap, WrldPathsAreNotWalls) {
  json f = wrld_floor(true);
  f.push_back(
      feature({{"type", "stairs"}}, {{"type", "LineString"}, {"coordinates", {{1, 1}, {9, 1}}}}));
  const VectorInput in = parse(f);
  EXPECT_TRUE(in.walls.empty());
  EXPECT_NE(in.warnings.front().find("type=stairs path (WRLD) -> ignore 1"), std::string::npos);
}

TEST(IndoorMap, UserRuleOverridesTheTable) {
  GeoJsonConfig config;
  config.role_rules = {parse_role_rule("type=wall:ignore")};
  EXPECT_NEAR(free_area(parse(wrld_floor(false), config)), 96.0, 0.01);  // only the stairs cut
  config.role_rules = {parse_role_rule("type=*:free")};  // everything free: the whole square
  EXPECT_NEAR(free_area(parse(wrld_floor(false), config)), 100.0, 1e-9);
}

TEST(IndoorMap, RoleRuleParsing) {
  const RoleRule r = parse_role_rule("indoor=glass:obstacle");
  EXPECT_EQ(r.key, "indoor");
  EXPECT_EQ(r.value, "glass");
  EXPECT_EQ(r.role, FeatureRole::kObstacle);
  EXPECT_THROW(parse_role_rule("indoor:obstacle"), std::invalid_argument);
  EXPECT_THROW(parse_role_rule("indoor=glass:solid"), std::invalid_argument);
  EXPECT_THROW(parse_role_rule("=x:free"), std::invalid_argument);
}

// IMDF: features carry "feature_type"; units name their level by level_id.
json imdf_feature(const std::string& type, json id, json properties, json geometry) {
  json f = feature(properties, geometry);
  f["feature_type"] = type;
  f["id"] = id;
  return f;
}

json imdf_building() {
  return json::array({
      imdf_feature("level", "L0", {{"ordinal", 0}, {"name", {{"en", "Ground"}}}},
                   box(0, 0, 10, 10)),
      imdf_feature("level", "L1", {{"ordinal", 1}, {"name", {{"en", "First"}}}}, box(0, 0, 6, 6)),
      imdf_feature("unit", "U1", {{"category", "room"}, {"level_id", "L0"}}, box(0, 0, 5, 10)),
      imdf_feature("unit", "U2", {{"category", "drywall"}, {"level_id", "L0"}},
                   box(4.9, 0, 5.1, 10)),
      imdf_feature("opening", "O1", {{"category", "pedestrian"}, {"level_id", "L0"}},
                   {{"type", "LineString"}, {"coordinates", {{5, 4}, {5, 5}}}}),
      imdf_feature("fixture", "F1", {{"category", "furniture"}, {"level_id", "L1"}},
                   box(1, 1, 2, 2)),
      imdf_feature("venue", "V", {{"category", "office"}}, box(-5, -5, 15, 15)),
  });
}

TEST(IndoorMap, ImdfNeedsALevelAndListsThem) {
  const std::string what = error_of(imdf_building());
  EXPECT_NE(what.find("2 levels"), std::string::npos) << what;
  EXPECT_NE(what.find("ordinal 0 'Ground'"), std::string::npos) << what;
  EXPECT_NE(what.find("ordinal 1 'First'"), std::string::npos) << what;
  GeoJsonConfig config;
  config.level = "3";
  EXPECT_NE(error_of(imdf_building(), config).find("no such level"), std::string::npos);
}

TEST(IndoorMap, ImdfLevelByOrdinalOrName) {
  GeoJsonConfig config;
  config.level = "0";
  const VectorInput ground = parse(imdf_building(), config);
  const auto regions = vector_free_regions(ground, {}, "mem");
  ASSERT_EQ(regions.size(), 1u);  // the opening (widened to 0.6 m) cuts the drywall unit
  EXPECT_NEAR(geometry::area(regions[0]), 100.0 - 2.0 + 0.2, 0.01);
  config.level = "first";  // names match case-insensitively
  const VectorInput first = parse(imdf_building(), config);
  EXPECT_NEAR(free_area(first), 36.0 - 1.0, 0.01);  // the fixture is cut
}

json osm_floors() {
  return json::array({
      feature({{"indoor", "room"}, {"level", "0;1"}, {"name", "hall"}}, box(0, 0, 10, 4)),
      feature({{"indoor", "wall"}, {"level", "0"}}, box(4.9, 0, 5.1, 4)),
      feature({{"door", "hinged"}, {"level", "0"}}, {{"type", "Point"}, {"coordinates", {5, 2}}}),
      feature({{"indoor", "column"}, {"level", "1"}}, box(2, 2, 3, 3)),
  });
}

TEST(IndoorMap, OsmSimpleIndoorTagging) {
  EXPECT_NE(error_of(osm_floors()).find("level 0, level 1"), std::string::npos)
      << error_of(osm_floors());
  GeoJsonConfig config;
  config.level = "0";
  const auto ground = vector_free_regions(parse(osm_floors(), config), {}, "mem");
  ASSERT_EQ(ground.size(), 1u);  // the 0.9 m door square cuts the wall
  EXPECT_NEAR(geometry::area(ground[0]), 40.0 - 0.8 + 0.9 * 0.2, 0.01);
  config.level = "1";
  EXPECT_NEAR(free_area(parse(osm_floors(), config)), 39.0, 0.01);
}

// An unpacked IMDF archive: one collection per feature type, features typed by file.
TEST(IndoorMap, ImdfDirectoryImportsAsOneCollection) {
  const auto dir = fpx::test::temp_path("imdf_archive_test");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  json levels = json::array(), units = json::array(), openings = json::array();
  for (json f : imdf_building()) {
    const std::string type = f["feature_type"];
    if (type != "opening") f.erase("feature_type");  // taken from the file name
    (type == "level" ? levels : type == "opening" ? openings : units).push_back(f);
  }
  const auto write = [&](const char* name, const json& features) {
    std::ofstream(dir / name) << json{{"type", "FeatureCollection"}, {"features", features}};
  };
  write("level.geojson", levels);
  write("unit.geojson", units);  // also holds the fixture and venue here, typed "unit"
  write("opening.geojson", openings);
  ASSERT_TRUE(is_imdf_directory(dir.string()));
  GeoJsonConfig config;
  config.coordinates = GeoJsonCoordinates::metric;
  config.level = "Ground";
  const VectorInput in = read_imdf_directory(dir.string(), config);
  const auto regions = vector_free_regions(in, {}, "mem");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(geometry::area(regions[0]), 100.0 - 2.0 + 0.2, 0.01);
  std::filesystem::remove_all(dir);
}

// ---- The real WRLD floors ------------------------------------------------------------

// Independent check: a 2 cm raster of outline - (obstacles - doors), projected with
// WGS84 meridian and prime-vertical radii at the data's mean latitude.
struct Raster {
  double lon0 = 0, lat0 = 0, mx = 0, my = 0;  // metres per degree
  Point2 to_m(const json& p) const {
    return {(p[0].get<double>() - lon0) * mx, (p[1].get<double>() - lat0) * my};
  }
};

bool inside(const std::vector<Point2>& ring, const Point2& q) {  // even-odd crossing rule
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y() > q.y()) != (ring[j].y() > q.y()) &&
        q.x() < ring[j].x() + (q.y() - ring[j].y()) * (ring[i].x() - ring[j].x()) /
                                  (ring[i].y() - ring[j].y()))
      in = !in;
  return in;
}

struct RasterAreas {
  double free_m2 = 0;     // outline - (obstacles - doors)
  double largest_m2 = 0;  // its largest 4-connected component: the reachable region
};

// Area of the largest 4-connected component of the `free` cells (breadth-first).
std::size_t largest_component(const std::vector<std::uint8_t>& free, int size) {
  std::vector<std::uint8_t> seen(free.size(), 0);
  std::vector<int> queue;
  std::size_t best = 0;
  for (int s = 0; s < size * size; ++s) {
    if (!free[s] || seen[s]) continue;
    queue.assign(1, s);
    seen[s] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int u = queue[head], x = u % size;
      for (const int v : {x > 0 ? u - 1 : -1, x + 1 < size ? u + 1 : -1, u - size, u + size})
        if (v >= 0 && v < size * size && free[v] && !seen[v]) {
          seen[v] = 1;
          queue.push_back(v);
        }
    }
    best = std::max(best, queue.size());
  }
  return best;
}

RasterAreas independent_free_area(const json& doc) {
  double lon_sum = 0, lat_sum = 0;
  int n = 0;
  for (const json& f : doc["features"])
    for (const json& p : f["geometry"]["coordinates"][0]) {
      lon_sum += p[0].get<double>();
      lat_sum += p[1].get<double>();
      ++n;
    }
  Raster r;
  r.lon0 = lon_sum / n;
  r.lat0 = lat_sum / n;
  const double a = 6378137.0, e2 = 6.69437999014e-3, phi = r.lat0 * M_PI / 180.0;
  const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
  r.my = a * (1.0 - e2) / (w * w * w) * M_PI / 180.0;
  r.mx = a / w * std::cos(phi) * M_PI / 180.0;
  const double cell = 0.02;
  const int size = 4000;  // 80 m x 80 m around the centre
  std::vector<std::uint8_t> outline(size * size, 0), blocked(size * size, 0), door(size * size, 0);
  const std::map<std::string, std::vector<std::uint8_t>*> layer = {{"building_outline", &outline},
                                                                   {"wall", &blocked},
                                                                   {"window", &blocked},
                                                                   {"inaccessible_space", &blocked},
                                                                   {"stairs", &blocked},
                                                                   {"elevator", &blocked},
                                                                   {"door", &door}};
  for (const json& f : doc["features"]) {
    const auto it = layer.find(f["properties"]["type"].get<std::string>());
    if (it == layer.end()) continue;
    std::vector<Point2> ring;
    for (const json& p : f["geometry"]["coordinates"][0]) ring.push_back(r.to_m(p));
    Eigen::AlignedBox2d b;
    for (const Point2& p : ring) b.extend(p);
    for (int iy = std::max(0, int((b.min().y() + 40) / cell)); iy < size; ++iy) {
      const double y = (iy + 0.5) * cell - 40;
      if (y > b.max().y()) break;
      for (int ix = std::max(0, int((b.min().x() + 40) / cell)); ix < size; ++ix) {
        const double x = (ix + 0.5) * cell - 40;
        if (x > b.max().x()) break;
        if (inside(ring, {x, y})) (*it->second)[iy * size + ix] = 1;
      }
    }
  }
  std::vector<std::uint8_t> free(size * size, 0);
  std::size_t free_cells = 0;
  for (int i = 0; i < size * size; ++i) {
    free[i] = outline[i] && !(blocked[i] && !door[i]);
    free_cells += free[i];
  }
  return {double(free_cells) * cell * cell, double(largest_component(free, size)) * cell * cell};
}

class WrldFloor : public ::testing::TestWithParam<std::string> {};

TEST_P(WrldFloor, FreeSpaceIsOutlineMinusObstaclesPlusDoors) {
  FPX_REQUIRE_DATA("maps/wrld_indoor");
  const std::string path = (test::data_dir() / "maps/wrld_indoor" / GetParam()).string();
  ImportConfig config;
  config.min_other_region_width_m = 0.0;  // keep every region for the area balance
  const Plan plan = import_plan(path, config);
  double area = geometry::area(plan.free);
  for (const auto& r : plan.other_regions) area += geometry::area(r);
  std::ifstream in(path);
  const json doc = json::parse(in);
  const RasterAreas expected = independent_free_area(doc);
  EXPECT_NEAR(area / expected.free_m2, 1.0, 0.003) << area << " vs raster " << expected.free_m2;
  // The reachable region (rooms joined through their doors) is the raster's largest
  // component. Not all of the free area: the files have rooms without a door feature
  // (a balcony on floor 2, eight offices on floor 3) and strips between windows and
  // the outline; those stay separate regions.
  const double reachable = geometry::area(plan.free);
  EXPECT_NEAR(reachable / expected.largest_m2, 1.0, 0.003)
      << reachable << " vs raster " << expected.largest_m2;
  // Every room of the file is labelled and drawn.
  std::size_t rooms = 0;
  for (const json& f : doc["features"]) {
    const std::string type = f["properties"]["type"].get<std::string>();
    rooms += type == "room" || type == "bathroom" || type == "hallway";
  }
  EXPECT_EQ(plan.rooms.size(), rooms);
  const std::string svg = plan_to_svg(plan);
  for (const auto& room : plan.rooms) {
    if (room.label.empty()) continue;
    EXPECT_NE(svg.find(">" + geometry::xml_escape(room.label) + "<"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Westport, WrldFloor,
                         ::testing::Values("westport-house-floor-2.geojson",
                                           "westport-house-floor-3.geojson"),
                         [](const auto& info) { return "floor_" + info.param.substr(21, 1); });

}  // namespace
}  // namespace fpx::floorplan

// GeoJSON reader: lon/lat squares against published WGS84 degree lengths,
// metric CRSs, roles, and one test per error.

#include "fpx/floorplan/geojson_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "fpx/floorplan/geojson_projection.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

namespace fs = std::filesystem;
using geometry::Point2;

fs::path write_fixture(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("fpx_geojson_") + info->test_suite_name() + "_" + info->name());
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

VectorInput read(const std::string& text, const GeoJsonConfig& config = {}) {
  return read_geojson(write_fixture("plan.geojson", text).string(), config);
}

std::string read_error(const std::string& text, const GeoJsonConfig& config = {}) {
  const fs::path path = write_fixture("bad.geojson", text);
  try {
    read_geojson(path.string(), config);
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12f", x);
  return b;
}

// A closed lon/lat (or metric) ring [[x0,y0],[x1,y0],[x1,y1],[x0,y1],[x0,y0]].
std::string box_ring(double x0, double y0, double x1, double y1) {
  const auto p = [](double x, double y) { return "[" + num(x) + ", " + num(y) + "]"; };
  return "[" + p(x0, y0) + ", " + p(x1, y0) + ", " + p(x1, y1) + ", " + p(x0, y1) + ", " +
         p(x0, y0) + "]";
}

std::string polygon_feature(const std::string& rings, const std::string& props = "{}") {
  return R"({"type": "Feature", "properties": )" + props +
         R"(, "geometry": {"type": "Polygon", "coordinates": [)" + rings + "]}}";
}

std::string collection(const std::string& features, const std::string& extra = "") {
  return R"({"type": "FeatureCollection", )" + extra + R"("features": [)" + features + "]}";
}

Eigen::AlignedBox2d box_of(const geometry::Ring& r) {
  Eigen::AlignedBox2d b;
  for (const Point2& p : r.points) b.extend(p);
  return b;
}

TEST(GeoJsonReader, LonLatSquareMatchesSphericalEarthWithinHalfPercent) {
  // 0.001 deg square at 47 deg N: on a sphere of mean radius R = 6371008.8 m the
  // sides are R dphi and R cos(phi) dlambda; the ellipsoid differs by < 0.5%.
  const double lat = 47.0, d = 0.001, R = 6371008.8, rad = std::numbers::pi / 180;
  const VectorInput in = read(collection(polygon_feature(box_ring(8.0, lat, 8.0 + d, lat + d))));
  ASSERT_EQ(in.free_areas.size(), 1u);
  const Eigen::Vector2d size = box_of(in.free_areas[0]).sizes();
  EXPECT_NEAR(size.x() / (R * std::cos(lat * rad) * d * rad), 1.0, 0.005);
  EXPECT_NEAR(size.y() / (R * d * rad), 1.0, 0.005);
  EXPECT_GT(geometry::signed_area(in.free_areas[0]), 0.0);  // normalised counter-clockwise
  // The origin is the centre of the data: the square is centred on (0, 0).
  EXPECT_LT(box_of(in.free_areas[0]).center().norm(), 1e-6);
  EXPECT_NE(in.units_note.find("local tangent plane"), std::string::npos);
}

TEST(GeoJsonReader, LonLatDegreeLengthsMatchPublishedWgs84Values) {
  // Published WGS84 lengths of one degree: at 45 deg, 111.132 km of latitude
  // and 78.847 km of longitude; at 60 deg, 111.412 km and 55.800 km.
  struct Case {
    double lat, lat_km, lon_km;
  };
  for (const Case c : {Case{45.0, 111.132, 78.847}, Case{60.0, 111.412, 55.800}}) {
    const double d = 0.001;
    const VectorInput in =
        read(collection(polygon_feature(box_ring(-3.0, c.lat - d / 2, -3.0 + d, c.lat + d / 2))));
    const Eigen::Vector2d size = box_of(in.free_areas[0]).sizes();
    EXPECT_NEAR(size.x(), c.lon_km, 0.0006) << "lat " << c.lat;  // km per deg = m per 0.001 deg
    EXPECT_NEAR(size.y(), c.lat_km, 0.0006) << "lat " << c.lat;
  }
}

TEST(GeoJsonReader, ConfiguredOriginMapsToZero) {
  GeoJsonConfig config;
  config.origin_lonlat_deg = Point2(8.0, 47.0);
  const VectorInput in =
      read(collection(polygon_feature(box_ring(8.0, 47.0, 8.001, 47.001))), config);
  EXPECT_LT(box_of(in.free_areas[0]).min().norm(), 1e-9);
}

TEST(GeoJsonReader, PolygonHolesGoToFreePolygons) {
  const std::string rings = box_ring(0, 0, 10, 10) + ", " + box_ring(4, 4, 6, 6);
  GeoJsonConfig config;
  config.coordinates = GeoJsonCoordinates::metric;
  const VectorInput in = read(collection(polygon_feature(rings)), config);
  EXPECT_TRUE(in.free_areas.empty());
  ASSERT_EQ(in.free_polygons.size(), 1u);
  const auto& poly = in.free_polygons[0];
  ASSERT_EQ(poly.holes.size(), 1u);
  EXPECT_GT(geometry::signed_area(poly.outer), 0.0);
  EXPECT_LT(geometry::signed_area(poly.holes[0]), 0.0);
  EXPECT_NEAR(geometry::area(poly), 96.0, 1e-12);
  EXPECT_EQ(poly.outer.points.size(), 4u);  // closing position dropped
}

TEST(GeoJsonReader, MetricByConfigAndByLegacyCrs) {
  const std::string feature = polygon_feature(box_ring(500000, 5200000, 500012, 5200008));
  const std::string crs =
      R"("crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::25832"}}, )";
  const VectorInput by_crs = read(collection(feature, crs));
  EXPECT_NEAR(geometry::signed_area(by_crs.free_areas[0]), 96.0, 1e-6);
  EXPECT_TRUE(by_crs.free_areas[0].points[0].isApprox(Point2(500000, 5200000)));
  EXPECT_NE(by_crs.units_note.find("25832"), std::string::npos);
  GeoJsonConfig config;
  config.coordinates = GeoJsonCoordinates::metric;
  config.metric_scale = 0.5;
  EXPECT_NEAR(geometry::signed_area(read(collection(feature), config).free_areas[0]), 24.0, 1e-6);
}

TEST(GeoJsonReader, WebMercatorIsUnprojectedToGroundMetres) {
  // Web Mercator stretches by sec(lat): 100 units at 60 deg N are ~50 m on the
  // ground (sphere vs ellipsoid: within 0.5%).
  const double R = 6378137.0, lat = 60.0 * std::numbers::pi / 180;
  const double y0 = R * std::log(std::tan(std::numbers::pi / 4 + lat / 2));
  const std::string crs = R"("crs": {"type": "name", "properties": {"name": "EPSG:3857"}}, )";
  const VectorInput in =
      read(collection(polygon_feature(box_ring(1e6, y0, 1e6 + 100, y0 + 100)), crs));
  const Eigen::Vector2d size = box_of(in.free_areas[0]).sizes();
  EXPECT_NEAR(size.x(), 50.0, 0.25);
  EXPECT_NEAR(size.y(), 50.0, 0.25);
}

TEST(GeoJsonReader, RolesWallsObstaclesStart) {
  GeoJsonConfig config;
  config.coordinates = GeoJsonCoordinates::metric;
  const std::string features =
      polygon_feature(box_ring(0, 0, 10, 8)) + "," +
      R"({"type": "Feature", "properties": {"layer": "partition"}, "geometry": {"type": "LineString", "coordinates": [[5, 0], [5, 3]]}},)" +
      R"({"type": "Feature", "properties": null, "geometry": {"type": "MultiLineString", "coordinates": [[[1, 1], [2, 1]], [[1, 2], [2, 2]]]}},)" +
      polygon_feature(box_ring(20, 0, 22, 2), R"({"fpx:role": "wall"})") + "," +
      polygon_feature(box_ring(1, 5, 3, 6),
                      R"({"fpx:role": "obstacle", "height_m": 2.5, "name": "shelf"})") +
      "," + polygon_feature(box_ring(6, 5, 7, 6), R"({"fpx:role": "obstacle"})") + "," +
      R"({"type": "Feature", "properties": {"fpx:role": "start"}, "geometry": {"type": "Point", "coordinates": [1.5, 0.5]}},)" +
      R"({"type": "Feature", "properties": {"fpx:role": "ignore"}, "geometry": {"type": "Polygon", "coordinates": "not even checked"}},)" +
      R"({"type": "Feature", "properties": {}, "geometry": null})";
  const VectorInput in = read(collection(features), config);
  EXPECT_EQ(in.free_areas.size(), 1u);
  ASSERT_EQ(in.walls.size(), 4u);
  EXPECT_EQ(in.walls[0].layer, "partition");
  EXPECT_FALSE(in.walls[0].closed);
  EXPECT_TRUE(in.walls[3].closed);
  EXPECT_EQ(in.walls[3].points.size(), 4u);
  ASSERT_EQ(in.obstacles.size(), 1u);  // with a height: a footprint standing in the free space
  EXPECT_EQ(in.obstacles[0].label, "shelf");
  EXPECT_DOUBLE_EQ(in.obstacles[0].height_m, 2.5);
  ASSERT_EQ(in.solids.size(), 1u);  // without: a solid cut from the free space
  EXPECT_NEAR(geometry::area(in.solids[0]), 1.0, 1e-12);
  ASSERT_TRUE(in.start.has_value());
  EXPECT_TRUE(in.start->isApprox(Point2(1.5, 0.5)));
}

TEST(GeoJsonReader, BareGeometryFeatureAndGeometryCollection) {
  GeoJsonConfig config;
  config.coordinates = GeoJsonCoordinates::metric;
  const std::string bare = R"({"type": "Polygon", "coordinates": [)" + box_ring(0, 0, 2, 3) + "]}";
  EXPECT_NEAR(geometry::signed_area(read(bare, config).free_areas[0]), 6.0, 1e-12);
  EXPECT_EQ(read(polygon_feature(box_ring(0, 0, 1, 1)), config).free_areas.size(), 1u);
  const std::string gc =
      R"({"type": "GeometryCollection", "geometries": [{"type": "MultiPolygon", "coordinates": [[)" +
      box_ring(0, 0, 1, 1) + "], [" + box_ring(2, 0, 3, 1) +
      R"(]]}, {"type": "LineString", "coordinates": [[0, 0], [1, 1], [1, 1], [2, 0]]}]})";
  const VectorInput in = read(gc, config);
  EXPECT_EQ(in.free_areas.size(), 2u);
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_EQ(in.walls[0].points.size(), 3u);  // repeated position dropped
}

TEST(GeoJsonReader, FarFlungLonLatWarns) {
  // Metres mistaken for degrees: a "10 m" room read as 10 degrees.
  const VectorInput in = read(collection(polygon_feature(box_ring(0, 0, 10, 8))));
  ASSERT_FALSE(in.warnings.empty());
  EXPECT_NE(in.warnings.back().find("coordinates: metric"), std::string::npos);
}

TEST(GeoJsonReader, OfficeAsset) {
  const fs::path path = fs::path(FPX_SOURCE_DIR) / "assets/plans/office.geojson";
  const VectorInput in = read_geojson(path.string());
  // A 30 m x 20 m office with a 0.5 m x 0.5 m column (hole).
  ASSERT_EQ(in.free_polygons.size(), 1u);
  EXPECT_NEAR(geometry::area(in.free_polygons[0]), 600.0 - 0.25, 0.05);
  const Eigen::AlignedBox2d box = box_of(in.free_polygons[0].outer);
  EXPECT_NEAR(box.sizes().x(), 30.0, 0.01);
  EXPECT_NEAR(box.sizes().y(), 20.0, 0.01);
  ASSERT_EQ(in.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(in.obstacles[0].height_m, 2.0);
  EXPECT_EQ(in.walls.size(), 1u);
  ASSERT_TRUE(in.start.has_value());
  EXPECT_TRUE((*in.start - box.min()).isApprox(Point2(2, 2), 1e-3));
}

TEST(GeoJsonProjection, AntimeridianWraps) {
  const LocalTangentPlane plane = LocalTangentPlane::at(179.9995, 0.0);
  const Point2 east = plane.project(-179.9995, 0.0);  // 0.001 deg east, across 180
  EXPECT_NEAR(east.x(), 111.319, 0.001);              // 1 deg of equator = 111.319 km
  EXPECT_NEAR(east.y(), 0.0, 1e-9);
}

// ---- errors ----

TEST(GeoJsonReaderErrors, UnreadableFile) {
  EXPECT_THROW(read_geojson("/nonexistent/plan.geojson"), geometry::InputError);
}

TEST(GeoJsonReaderErrors, MalformedJson) {
  EXPECT_NE(read_error(R"({"type": "FeatureCollection", "features": [)").find("malformed JSON"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, WrongTypes) {
  EXPECT_NE(read_error(R"({"type": "FeatureCollection", "features": {}})").find("features"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"features": []})").find("type"), std::string::npos);
  EXPECT_NE(read_error(R"({"type": "Polygon", "coordinates": "square"})").find("coordinates"),
            std::string::npos);
  EXPECT_NE(
      read_error(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, "0"], [1, 1], [0, 0]]]})")
          .find("expected a number"),
      std::string::npos);
  EXPECT_NE(read_error(polygon_feature(box_ring(0, 0, 1, 1), "[1, 2]")).find("properties"),
            std::string::npos);
  EXPECT_NE(
      read_error(R"({"type": "Circle", "coordinates": [0, 0]})").find("unknown geometry type"),
      std::string::npos);
  EXPECT_NE(read_error(polygon_feature(box_ring(0, 0, 1, 1), R"({"fpx:role": "doorway"})"))
                .find("unknown role"),
            std::string::npos);
  EXPECT_NE(read_error(polygon_feature(box_ring(0, 0, 1, 1),
                                       R"({"fpx:role": "obstacle", "height_m": "tall"})"))
                .find("height_m"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, RingWithFewerThanFourPositions) {
  const std::string what =
      read_error(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]})");
  EXPECT_NE(what.find("at least 4 positions"), std::string::npos) << what;
  EXPECT_NE(what.find("coordinates[0]"), std::string::npos) << what;
}

TEST(GeoJsonReaderErrors, UnclosedRing) {
  EXPECT_NE(read_error(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]})")
                .find("not closed"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, DegenerateRing) {
  EXPECT_NE(read_error(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [2, 0], [0, 0]]]})")
                .find("degenerate"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, NanAndOverflowAreRejected) {
  // JSON has no NaN/Inf literals; both spellings fail at parse time.
  EXPECT_NE(read_error(R"({"type": "Point", "coordinates": [NaN, 1]})").find("malformed JSON"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"type": "Point", "coordinates": [1e999, 1]})").find("malformed JSON"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, LonLatOutOfRange) {
  const std::string what = read_error(collection(polygon_feature(box_ring(179.5, 10, 180.5, 11))));
  EXPECT_NE(what.find("out of range"), std::string::npos) << what;
  EXPECT_NE(
      read_error(collection(polygon_feature(box_ring(0, 89.5, 1, 90.5)))).find("out of range"),
      std::string::npos);
}

TEST(GeoJsonReaderErrors, NothingUsable) {
  const std::string only_obstacle = collection(
      polygon_feature(box_ring(0, 0, 0.001, 0.001), R"({"fpx:role": "obstacle"})") +
      R"(, {"type": "Feature", "properties": {"fpx:role": "start"}, "geometry": {"type": "Point", "coordinates": [0, 0]}})");
  const std::string what = read_error(only_obstacle);
  EXPECT_NE(what.find("nothing usable"), std::string::npos) << what;
  EXPECT_NE(read_error(collection("")).find("nothing usable"), std::string::npos);
}

TEST(GeoJsonReaderErrors, UnknownCrs) {
  const std::string crs = R"("crs": {"type": "name", "properties": {"name": "my-local-grid"}}, )";
  EXPECT_NE(read_error(collection(polygon_feature(box_ring(0, 0, 1, 1)), crs)).find("crs"),
            std::string::npos);
}

TEST(GeoJsonReaderErrors, TwoStarts) {
  const std::string start =
      R"({"type": "Feature", "properties": {"fpx:role": "start"}, "geometry": {"type": "Point", "coordinates": [0, 0]}})";
  EXPECT_NE(read_error(collection(polygon_feature(box_ring(0, 0, 0.001, 0.001)) + "," + start +
                                  "," + start))
                .find("more than one"),
            std::string::npos);
}

}  // namespace
}  // namespace fpx::floorplan

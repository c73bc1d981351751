#pragma once
// DXF test helpers: drawings from (group code, value) pairs, written to
// per-test temporary files and read back.

#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "fpx/floorplan/dxf_reader.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan::dxf_test {

namespace fs = std::filesystem;
using geometry::Point2;
using Pairs = std::vector<std::pair<int, std::string>>;
inline constexpr double kPi = std::numbers::pi;

// The shortest text that reads back as the same double.
inline std::string num(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

// DXF text from (code, value) pairs.
inline std::string dxf_text(const Pairs& pairs) {
  std::string s;
  for (const auto& [code, value] : pairs) s += std::to_string(code) + "\n" + value + "\n";
  return s;
}

// A drawing: optional header $INSUNITS, optional BLOCKS body, then ENTITIES.
inline std::string drawing(const Pairs& entities, int insunits = -1, const Pairs& blocks = {}) {
  Pairs all;
  if (insunits >= 0)
    all.insert(all.end(), {{0, "SECTION"},
                           {2, "HEADER"},
                           {9, "$ACADVER"},
                           {1, "AC1015"},
                           {9, "$INSUNITS"},
                           {70, std::to_string(insunits)},
                           {0, "ENDSEC"}});
  if (!blocks.empty()) {
    all.insert(all.end(), {{0, "SECTION"}, {2, "BLOCKS"}});
    all.insert(all.end(), blocks.begin(), blocks.end());
    all.push_back({0, "ENDSEC"});
  }
  all.insert(all.end(), {{0, "SECTION"}, {2, "ENTITIES"}});
  all.insert(all.end(), entities.begin(), entities.end());
  all.insert(all.end(), {{0, "ENDSEC"}, {0, "EOF"}});
  return dxf_text(all);
}

// Each test writes its fixture into its own temporary directory.
inline fs::path write_fixture(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("fpx_dxf_") + info->test_suite_name() + "_" + info->name());
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline VectorInput read(const std::string& text, const DxfConfig& config = {}) {
  return read_dxf(write_fixture("drawing.dxf", text).string(), config);
}

inline std::string read_error(const std::string& text, const DxfConfig& config = {}) {
  const fs::path path = write_fixture("bad.dxf", text);
  try {
    read_dxf(path.string(), config);
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

inline Pairs line(const std::string& layer, double x0, double y0, double x1, double y1) {
  return {{0, "LINE"}, {8, layer},    {10, num(x0)}, {20, num(y0)},
          {30, "0"},   {11, num(x1)}, {21, num(y1)}, {31, "0"}};
}

inline Pairs operator+(Pairs a, const Pairs& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A closed LWPOLYLINE through `points` (optional bulges, one per vertex).
inline Pairs lwpolyline(const std::string& layer, const std::vector<Point2>& points,
                        bool closed = true, const std::vector<double>& bulges = {}) {
  Pairs p = {
      {0, "LWPOLYLINE"}, {8, layer}, {90, std::to_string(points.size())}, {70, closed ? "1" : "0"}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    p.push_back({10, num(points[i].x())});
    p.push_back({20, num(points[i].y())});
    if (!bulges.empty()) p.push_back({42, num(bulges[i])});
  }
  return p;
}

inline Pairs rectangle(const std::string& layer, double x0, double y0, double x1, double y1) {
  return lwpolyline(layer, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// The warning that contains `what`, or "" when none does.
inline std::string warning_with(const VectorInput& in, const std::string& what) {
  for (const std::string& w : in.warnings)
    if (w.find(what) != std::string::npos) return w;
  return "";
}

}  // namespace fpx::floorplan::dxf_test

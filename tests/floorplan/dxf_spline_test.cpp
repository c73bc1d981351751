// SPLINE entities against independent truth: the rational quadratic circle, and
// the B-spline definition (Cox-de Boor recursion) written out here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dxf_test_util.hpp"
#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan {
namespace {

using namespace dxf_test;

struct SplineData {
  int degree = 3;
  std::vector<double> knots = {};
  std::vector<Point2> control = {};
  std::vector<double> weights = {};
  std::vector<Point2> fit = {};
  bool closed = false;
  std::optional<std::pair<Point2, Point2>> tangents = std::nullopt;
};

Pairs spline(const SplineData& s, const std::string& layer = "A-WALL") {
  Pairs p = {{0, "SPLINE"},
             {8, layer},
             {100, "AcDbSpline"},
             {70, std::to_string((s.closed ? 1 : 0) | (s.weights.empty() ? 0 : 4) | 8)},
             {71, std::to_string(s.degree)},
             {72, std::to_string(s.knots.size())},
             {73, std::to_string(s.control.size())},
             {74, std::to_string(s.fit.size())}};
  if (s.tangents) {
    p = p + Pairs{{12, num(s.tangents->first.x())},  {22, num(s.tangents->first.y())},  {32, "0"},
                  {13, num(s.tangents->second.x())}, {23, num(s.tangents->second.y())}, {33, "0"}};
  }
  for (const double k : s.knots) p.push_back({40, num(k)});
  for (const double w : s.weights) p.push_back({41, num(w)});
  for (const Point2& c : s.control) p = p + Pairs{{10, num(c.x())}, {20, num(c.y())}, {30, "0"}};
  for (const Point2& f : s.fit) p = p + Pairs{{11, num(f.x())}, {21, num(f.y())}, {31, "0"}};
  return p;
}

// N_{i,p}(u) by its recursive definition; the last knot belongs to the last span.
double basis(int i, int p, double u, const std::vector<double>& U) {
  const auto k = [&](int j) { return U[static_cast<std::size_t>(j)]; };
  if (p == 0) {
    const bool last = u == U.back() && k(i) < k(i + 1) && k(i + 1) == U.back();
    return (k(i) <= u && u < k(i + 1)) || last ? 1.0 : 0.0;
  }
  double left = 0.0, right = 0.0;
  if (k(i + p) > k(i)) left = (u - k(i)) / (k(i + p) - k(i)) * basis(i, p - 1, u, U);
  if (k(i + p + 1) > k(i + 1))
    right = (k(i + p + 1) - u) / (k(i + p + 1) - k(i + 1)) * basis(i + 1, p - 1, u, U);
  return left + right;
}

Point2 reference(const SplineData& s, double u) {
  Point2 num_sum = Point2::Zero();
  double den = 0.0;
  for (int i = 0; i < static_cast<int>(s.control.size()); ++i) {
    const double w = s.weights.empty() ? 1.0 : s.weights[static_cast<std::size_t>(i)];
    const double n = basis(i, s.degree, u, s.knots) * w;
    num_sum += n * s.control[static_cast<std::size_t>(i)];
    den += n;
  }
  return num_sum / den;
}

std::vector<Point2> dense(const SplineData& s, int samples = 20000) {
  const double a = s.knots[static_cast<std::size_t>(s.degree)];
  const double b = s.knots[s.control.size()];
  std::vector<Point2> out;
  for (int i = 0; i <= samples; ++i) out.push_back(reference(s, a + (b - a) * i / samples));
  return out;
}

double distance_to_polyline(const Point2& p, const Polyline& pl) {
  double best = HUGE_VAL;
  const std::size_t n = pl.points.size(), edges = pl.closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i)
    best =
        std::min(best, geometry::point_segment_distance(p, {pl.points[i], pl.points[(i + 1) % n]}));
  return best;
}

// Every vertex lies on the curve and the curve stays within `tol` of the chords.
void expect_follows(const Polyline& pl, const std::vector<Point2>& curve, double tol) {
  double on_curve = 0.0, off_chords = 0.0;
  for (const Point2& v : pl.points) {
    double best = HUGE_VAL;
    for (const Point2& c : curve) best = std::min(best, (v - c).norm());
    on_curve = std::max(on_curve, best);
  }
  for (const Point2& c : curve) off_chords = std::max(off_chords, distance_to_polyline(c, pl));
  EXPECT_LT(on_curve, 2e-3);  // the dense samples are < 4e-3 apart
  EXPECT_LE(off_chords, tol + 1e-9);
}

const double kW = std::sqrt(0.5);

TEST(DxfSpline, RationalQuadraticQuarterCircleIsExact) {
  const SplineData s{2, {0, 0, 0, 1, 1, 1}, {{5, 0}, {5, 5}, {0, 5}}, {1, kW, 1}};
  const VectorInput in = read(drawing(spline(s)));
  ASSERT_EQ(in.walls.size(), 1u);
  const Polyline& pl = in.walls[0];
  EXPECT_EQ(pl.points.front(), Point2(5, 0));
  EXPECT_EQ(pl.points.back(), Point2(0, 5));
  for (const Point2& p : pl.points) EXPECT_NEAR(p.norm(), 5.0, 1e-12);
  double sagitta = 0.0;
  for (std::size_t i = 0; i + 1 < pl.points.size(); ++i)
    sagitta = std::max(sagitta, 5.0 - (0.5 * (pl.points[i] + pl.points[i + 1])).norm());
  EXPECT_LE(sagitta, 0.01);
  EXPECT_GT(sagitta, 0.0025);  // not ten times finer than asked
}

TEST(DxfSpline, ClosedNineControlPointCircle) {
  const SplineData s{2,
                     {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1},
                     {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}},
                     {1, kW, 1, kW, 1, kW, 1, kW, 1},
                     {},
                     true};
  const VectorInput in = read(drawing(spline(s)));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_TRUE(in.walls[0].closed);
  const double area = geometry::signed_area(geometry::Ring{in.walls[0].points});
  EXPECT_LE(area, kPi);
  EXPECT_GE(area, kPi - 0.01 * 2 * kPi);
}

struct ReferenceCase {
  std::string name;
  SplineData spline;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const ReferenceCase& c, std::ostream* os) { *os << c.name; }

class DxfSplineReference : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(DxfSplineReference, FollowsTheDefinitionWithinTolerance) {
  const SplineData& s = GetParam().spline;
  const VectorInput in = read(drawing(spline(s)));
  ASSERT_EQ(in.walls.size(), 1u);
  expect_follows(in.walls[0], dense(s), 0.01);
}

const std::vector<Point2> kZigzag = {{0, 0}, {1, 3}, {2, -1}, {4, 4}, {5, 0}, {7, 2}, {8, 0}};

INSTANTIATE_TEST_SUITE_P(
    Splines, DxfSplineReference,
    ::testing::Values(
        ReferenceCase{"cubic_bezier",
                      {3, {0, 0, 0, 0, 1, 1, 1, 1}, {{0, 0}, {1, 2}, {3, 2}, {4, 0}}}},
        ReferenceCase{"clamped_cubic_with_a_double_knot",
                      {3, {0, 0, 0, 0, 1, 2, 2, 4, 4, 4, 4}, kZigzag}},
        ReferenceCase{"rational_cubic",
                      {3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, kZigzag, {1, 2, 0.5, 1, 3, 1, 1}}},
        ReferenceCase{"unclamped_uniform_cubic", {3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, kZigzag}},
        ReferenceCase{"quintic", {5, {0, 0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 2, 2}, kZigzag}},
        ReferenceCase{"linear", {1, {0, 0, 1, 2, 3, 4, 5, 6, 6}, kZigzag}}),
    [](const auto& info) { return info.param.name; });

TEST(DxfSpline, FitPointsOnALineGiveTheLine) {
  SplineData s;
  s.fit = {{0, 0}, {1, 1}, {3, 3}, {4, 4}};
  const VectorInput in = read(drawing(spline(s)));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_EQ(in.walls[0].points.front(), Point2(0, 0));
  EXPECT_EQ(in.walls[0].points.back(), Point2(4, 4));
  for (const Point2& p : in.walls[0].points) EXPECT_NEAR(p.x(), p.y(), 1e-9);
}

// Nine fit points on a quarter circle of radius 5, with and without end tangents:
// the interpolating spline passes through them and stays near the circle.
class DxfSplineFit : public ::testing::TestWithParam<bool> {};

TEST_P(DxfSplineFit, PassesThroughTheFitPoints) {
  SplineData s;
  for (int i = 0; i <= 8; ++i)
    s.fit.emplace_back(5 * std::cos(kPi / 16 * i), 5 * std::sin(kPi / 16 * i));
  if (GetParam()) s.tangents = {{0, 1}, {-1, 0}};
  const VectorInput in = read(drawing(spline(s)));
  ASSERT_EQ(in.walls.size(), 1u);
  const Polyline& pl = in.walls[0];
  EXPECT_EQ(pl.points.front(), s.fit.front());
  EXPECT_EQ(pl.points.back(), s.fit.back());
  for (const Point2& f : s.fit) EXPECT_LE(distance_to_polyline(f, pl), 0.01);
  for (const Point2& p : pl.points) EXPECT_NEAR(p.norm(), 5.0, GetParam() ? 0.01 : 0.03);
}

INSTANTIATE_TEST_SUITE_P(Tangents, DxfSplineFit, ::testing::Bool(), [](const auto& info) {
  return std::string(info.param ? "with" : "without") + "_tangents";
});

struct InvalidCase {
  std::string name;
  SplineData spline;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const InvalidCase& c, std::ostream* os) { *os << c.name; }

class DxfSplineInvalid : public ::testing::TestWithParam<InvalidCase> {};

TEST_P(DxfSplineInvalid, IsSkippedAndCounted) {
  const VectorInput in = read(drawing(line("A-WALL", 0, 0, 1, 0) + spline(GetParam().spline)));
  EXPECT_EQ(in.walls.size(), 1u);
  EXPECT_EQ(warning_with(in, "SPLINE"),
            "1 SPLINE entities skipped: invalid knots, weights or counts");
}

const std::vector<Point2> kFour = {{0, 0}, {1, 2}, {3, 2}, {4, 0}};

INSTANTIATE_TEST_SUITE_P(
    Splines, DxfSplineInvalid,
    ::testing::Values(
        InvalidCase{"too_few_knots", {3, {0, 0, 0, 1, 1, 1}, kFour}},
        InvalidCase{"decreasing_knots", {3, {0, 0, 0, 0, 1, 0.5, 1, 1}, kFour}},
        InvalidCase{"negative_weight", {3, {0, 0, 0, 0, 1, 1, 1, 1}, kFour, {1, -1, 1, 1}}},
        InvalidCase{"weights_miscounted", {3, {0, 0, 0, 0, 1, 1, 1, 1}, kFour, {1, 1}}},
        InvalidCase{"degree_zero", {0, {0, 1, 2, 3, 4}, kFour}},
        InvalidCase{"empty_domain", {3, {0, 0, 0, 0, 0, 0, 0, 0}, kFour}},
        InvalidCase{"one_fit_point", {3, {}, {}, {}, {{1, 1}}}}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace fpx::floorplan

#include "dxf_spline.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

namespace fpx::floorplan::dxf {

namespace {

constexpr int kMaxDegree = 25;
constexpr int kMaxDepth = 30;

// The knot span [U[k], U[k+1]) holding u, p <= k < nc (The NURBS Book A2.1).
int find_span(const std::vector<double>& U, int p, int nc, double u) {
  if (u >= U[static_cast<std::size_t>(nc)]) {
    int k = nc - 1;
    while (k > p && !(U[static_cast<std::size_t>(k)] < U[static_cast<std::size_t>(k + 1)])) --k;
    return k;
  }
  const auto first = U.begin() + p, last = U.begin() + nc;
  const auto it = std::upper_bound(first, last + 1, u);
  return std::max(p, static_cast<int>(it - U.begin()) - 1);
}

// The p + 1 basis functions that do not vanish on span k at u (The NURBS Book A2.2).
std::vector<double> basis(const std::vector<double>& U, int p, int k, double u) {
  std::vector<double> N(static_cast<std::size_t>(p + 1), 0.0), left(N.size()), right(N.size());
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[static_cast<std::size_t>(j)] = u - U[static_cast<std::size_t>(k + 1 - j)];
    right[static_cast<std::size_t>(j)] = U[static_cast<std::size_t>(k + j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double denom =
          right[static_cast<std::size_t>(r + 1)] + left[static_cast<std::size_t>(j - r)];
      const double temp = denom != 0.0 ? N[static_cast<std::size_t>(r)] / denom : 0.0;
      N[static_cast<std::size_t>(r)] = saved + right[static_cast<std::size_t>(r + 1)] * temp;
      saved = left[static_cast<std::size_t>(j - r)] * temp;
    }
    N[static_cast<std::size_t>(j)] = saved;
  }
  return N;
}

bool finite(const Point2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

struct Refiner {
  const BSpline& s;
  double tolerance;
  int budget;  // chords left for this knot span
  std::vector<Point2>& out;

  // The curve at the quarter points within 0.9 tolerance of the chord: the margin
  // covers a maximum that falls between the samples.
  bool flat(double a, double b, const Point2& pa, const Point2& pb) const {
    for (const double f : {0.25, 0.5, 0.75})
      if (geometry::point_segment_distance(spline_point(s, a + f * (b - a)), {pa, pb}) >
          0.9 * tolerance)
        return false;
    return true;
  }

  void refine(double a, double b, int depth) {
    const Point2 pa = out.back(), pb = spline_point(s, b);
    if (depth < kMaxDepth && budget > 1 && !flat(a, b, pa, pb)) {
      const double m = 0.5 * (a + b);
      refine(a, m, depth + 1);
      refine(m, b, depth + 1);
      return;
    }
    out.push_back(pb);
    --budget;
  }
};

std::vector<Point2> without_repeats(const std::vector<Point2>& points) {
  std::vector<Point2> out;
  for (const Point2& p : points)
    if (out.empty() || (p - out.back()).norm() > 1e-12 * std::max(1.0, p.norm())) out.push_back(p);
  return out;
}

// Chord-length parameters in [0, 1]; empty when the points have no extent.
std::vector<double> chord_parameters(const std::vector<Point2>& q, double& total) {
  total = 0.0;
  for (std::size_t i = 1; i < q.size(); ++i) total += (q[i] - q[i - 1]).norm();
  if (!(total > 0.0) || !std::isfinite(total)) return {};
  std::vector<double> u(q.size(), 0.0);
  for (std::size_t i = 1; i < q.size(); ++i) u[i] = u[i - 1] + (q[i] - q[i - 1]).norm() / total;
  u.back() = 1.0;
  return u;
}

// Clamped knots: p + 1 zeros, the interior knots, p + 1 ones.
std::vector<double> clamped(int p, const std::vector<double>& interior) {
  std::vector<double> U(static_cast<std::size_t>(p + 1), 0.0);
  U.insert(U.end(), interior.begin(), interior.end());
  U.insert(U.end(), static_cast<std::size_t>(p + 1), 1.0);
  return U;
}

// Averages of p consecutive parameters starting at `first`, `count` of them (NURBS Book 9.8).
std::vector<double> averaged(const std::vector<double>& u, int p, int first, int count) {
  std::vector<double> knots;
  for (int j = first; j < first + count; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i) sum += u[static_cast<std::size_t>(i)];
    knots.push_back(sum / p);
  }
  return knots;
}

using Triplets = std::vector<Eigen::Triplet<double>>;

void add_basis_row(Triplets& t, int row, const std::vector<double>& U, int p, int nc, double u) {
  const int k = find_span(U, p, nc, u);
  const std::vector<double> N = basis(U, p, k, u);
  for (int j = 0; j <= p; ++j) t.emplace_back(row, k - p + j, N[static_cast<std::size_t>(j)]);
}

std::optional<std::vector<Point2>> solve(int n, const Triplets& t, const Eigen::MatrixX2d& rhs) {
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixX2d x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) return std::nullopt;
  std::vector<Point2> control;
  for (int i = 0; i < n; ++i) control.emplace_back(x(i, 0), x(i, 1));
  return control;
}

Point2 unit_or(const std::optional<Point2>& t, const Point2& fallback) {
  const Point2 v = t && t->norm() > 0.0 && finite(*t) ? *t : fallback;
  return v.normalized();
}

}  // namespace

std::optional<std::string> spline_problem(const BSpline& s) {
  const int p = s.degree, nc = static_cast<int>(s.control.size());
  if (p < 1 || p > kMaxDegree)
    return "degree " + std::to_string(p) + " outside 1.." + std::to_string(kMaxDegree);
  if (nc < p + 1)
    return std::to_string(nc) + " control points, degree " + std::to_string(p) + " needs " +
           std::to_string(p + 1);
  if (s.knots.size() != static_cast<std::size_t>(nc + p + 1))
    return std::to_string(s.knots.size()) + " knots, expected " + std::to_string(nc + p + 1);
  for (std::size_t i = 0; i < s.knots.size(); ++i)
    if (!std::isfinite(s.knots[i]) || (i > 0 && s.knots[i] < s.knots[i - 1]))
      return "knots not non-decreasing";
  if (!(s.knots[static_cast<std::size_t>(nc)] > s.knots[static_cast<std::size_t>(p)]))
    return "empty knot domain";
  if (!s.weights.empty() && s.weights.size() != s.control.size())
    return std::to_string(s.weights.size()) + " weights for " + std::to_string(nc) +
           " control points";
  for (const double w : s.weights)
    if (!(w > 0.0) || !std::isfinite(w)) return "weights must be positive";
  for (const Point2& c : s.control)
    if (!finite(c)) return "non-finite control point";
  return std::nullopt;
}

Point2 spline_point(const BSpline& s, double t) {
  const int p = s.degree, nc = static_cast<int>(s.control.size());
  const double u =
      std::clamp(t, s.knots[static_cast<std::size_t>(p)], s.knots[static_cast<std::size_t>(nc)]);
  const int k = find_span(s.knots, p, nc, u);
  const std::vector<double> N = basis(s.knots, p, k, u);
  Point2 numerator = Point2::Zero();
  double denominator = 0.0;
  for (int j = 0; j <= p; ++j) {
    const auto i = static_cast<std::size_t>(k - p + j);
    const double w = s.weights.empty() ? 1.0 : s.weights[i];
    numerator += N[static_cast<std::size_t>(j)] * w * s.control[i];
    denominator += N[static_cast<std::size_t>(j)] * w;
  }
  return numerator / denominator;
}

std::vector<Point2> discretize_spline(const BSpline& s, const ChordRule& rule) {
  const int p = s.degree, nc = static_cast<int>(s.control.size());
  std::vector<Point2> out{spline_point(s, s.knots[static_cast<std::size_t>(p)])};
  const int pieces = p == 1 ? 1 : 4;
  const auto U = [&](int i) { return s.knots[static_cast<std::size_t>(i)]; };
  for (int k = p; k < nc; ++k) {
    const double a = s.knots[static_cast<std::size_t>(k)],
                 b = s.knots[static_cast<std::size_t>(k + 1)];
    if (!(b > a)) continue;
    Refiner refiner{s, rule.tolerance, std::max(pieces, rule.max_segments), out};
    for (int q = 0; q < pieces; ++q)
      refiner.refine(a + (b - a) * q / pieces, q + 1 == pieces ? b : a + (b - a) * (q + 1) / pieces,
                     0);
  }
  // Clamped ends are the end control points exactly (a room closed by a spline
  // must not leak through a rounding gap).
  if (U(0) == U(p)) out.front() = s.control.front();
  if (U(nc) == U(nc + p)) out.back() = s.control.back();
  return out;
}

BSpline interpolate_spline(const std::vector<Point2>& fit, int degree,
                           const std::optional<Point2>& start_tangent,
                           const std::optional<Point2>& end_tangent) {
  const std::vector<Point2> q = without_repeats(fit);
  const int m = static_cast<int>(q.size());
  double total = 0.0;
  const std::vector<double> u = chord_parameters(q, total);
  if (m < 2 || u.empty()) return {};
  const bool tangents = start_tangent || end_tangent;
  const int p = std::min(std::clamp(degree, 1, 3), tangents ? m + 1 : m - 1);
  if (p == 1)  // a polyline through the points
    return {1, clamped(1, {u.begin() + 1, u.end() - 1}), q, {}};
  const int nc = tangents ? m + 2 : m;
  Triplets t;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(nc, 2);
  BSpline s;
  s.degree = p;
  if (!tangents) {
    s.knots = clamped(p, averaged(u, p, 1, m - 1 - p));
    for (int k = 0; k < m; ++k) {
      add_basis_row(t, k, s.knots, p, nc, u[static_cast<std::size_t>(k)]);
      rhs.row(k) = q[static_cast<std::size_t>(k)].transpose();
    }
  } else {
    // NURBS Book 9.2.2: P0 = Q0, P1 - P0 = U[p+1] / p D0, the inner points,
    // P[nc-1] - P[nc-2] = (1 - U[m+1]) / p D1, P[nc-1] = Q[m-1]; |D| = total chord length.
    s.knots = clamped(p, averaged(u, p, 0, m - p + 1));
    const Point2 d0 = total * unit_or(start_tangent, q[1] - q[0]);
    const Point2 d1 = total * unit_or(end_tangent, q[static_cast<std::size_t>(m - 1)] -
                                                       q[static_cast<std::size_t>(m - 2)]);
    t.emplace_back(0, 0, 1.0);
    rhs.row(0) = q.front().transpose();
    t.emplace_back(1, 0, -1.0);
    t.emplace_back(1, 1, 1.0);
    rhs.row(1) = (s.knots[static_cast<std::size_t>(p + 1)] / p * d0).transpose();
    for (int k = 1; k + 1 < m; ++k) {
      add_basis_row(t, k + 1, s.knots, p, nc, u[static_cast<std::size_t>(k)]);
      rhs.row(k + 1) = q[static_cast<std::size_t>(k)].transpose();
    }
    t.emplace_back(nc - 2, nc - 2, -1.0);
    t.emplace_back(nc - 2, nc - 1, 1.0);
    rhs.row(nc - 2) = ((1.0 - s.knots[static_cast<std::size_t>(m + 1)]) / p * d1).transpose();
    t.emplace_back(nc - 1, nc - 1, 1.0);
    rhs.row(nc - 1) = q.back().transpose();
  }
  auto control = solve(nc, t, rhs);
  if (!control) return {};
  s.control = std::move(*control);
  s.control.front() = q.front();  // the end conditions, exactly
  s.control.back() = q.back();
  return s;
}

}  // namespace fpx::floorplan::dxf

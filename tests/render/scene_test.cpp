// render::Scene against analytic truth: slab intersections with a box, plane
// intersections, and segment occlusion by a finite wall.

#include "fpx/render/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using fpx::geometry::TextureClass;
using fpx::geometry::TriangleMesh;
using fpx::render::CastMethod;
using fpx::render::CastOptions;
using fpx::render::Hit;
using fpx::render::Ray;
using fpx::render::Scene;
using fpx::render::Segment;

// Axis-aligned box [lo, hi]; face f (0: -x, 1: +x, 2: -y, 3: +y, 4: -z, 5: +z)
// is triangles 2f and 2f + 1.
TriangleMesh box_mesh(const Vector3d& lo, const Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.add_vertex({i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()});
  // Each face as four corner indices in cyclic order.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int f = 0; f < 6; ++f) {
    const auto kind = TriangleMesh::SurfaceKind(f % 4);
    const auto texture = TextureClass(f % 3);
    m.add_triangle(faces[f][0], faces[f][1], faces[f][2], texture, kind);
    m.add_triangle(faces[f][0], faces[f][2], faces[f][3], texture, kind);
  }
  return m;
}

// Quad in the plane x = x0 covering |y| <= half, |z| <= half.
TriangleMesh wall_x(double x0, double half) {
  TriangleMesh m;
  m.add_vertex({x0, -half, -half});
  m.add_vertex({x0, half, -half});
  m.add_vertex({x0, half, half});
  m.add_vertex({x0, -half, half});
  m.add_triangle(0, 1, 2, TextureClass::kTextured, TriangleMesh::kWall);
  m.add_triangle(0, 2, 3, TextureClass::kTextured, TriangleMesh::kWall);
  return m;
}

// Slab method: entry distance of the ray into the box and the face it enters
// through, or +inf when it misses (origin outside the box).
double slab(const Vector3d& o, const Vector3d& d, const Vector3d& lo, const Vector3d& hi,
            int* face) {
  double t_in = -INFINITY, t_out = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    const double near = std::min(t0, t1), far = std::max(t0, t1);
    if (near > t_in) {
      t_in = near;
      *face = 2 * k + (t0 < t1 ? 0 : 1);
    }
    t_out = std::min(t_out, far);
  }
  return (t_in <= t_out && t_in > 0) ? t_in : INFINITY;
}

Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

TEST(Scene, BoxHitsMatchSlabIntersection) {
  const Vector3d lo(1.0, -2.0, 0.5), hi(3.5, 1.0, 2.0);
  const TriangleMesh mesh = box_mesh(lo, hi);
  // Default scene, and a robust one whose triangles are split to edges <= 0.4 m
  // (hits must still name the original triangle).
  fpx::render::SceneConfig split;
  split.robust = true;
  split.max_edge_m = 0.4;
  for (const fpx::render::SceneConfig& config : {fpx::render::SceneConfig{}, split}) {
    const Scene scene(mesh, config);
    ASSERT_EQ(scene.triangle_count(), 12u);
    EXPECT_EQ(scene.primitive_count() > 12u, config.max_edge_m > 0.0);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Ray> rays;
    std::vector<double> truth;
    std::vector<int> faces;
    for (int i = 0; i < 2000; ++i) {
      // Origins on a sphere of radius 10 around the box; half aimed at a point in
      // the box (hits), half in a random direction (mostly misses).
      const Vector3d centre = 0.5 * (lo + hi);
      const Vector3d o = centre + 10.0 * random_unit(rng);
      Vector3d d;
      if (i % 2 == 0) {
        const Vector3d target(lo.x() + u(rng) * (hi.x() - lo.x()),
                              lo.y() + u(rng) * (hi.y() - lo.y()),
                              lo.z() + u(rng) * (hi.z() - lo.z()));
        d = (target - o).normalized();
      } else {
        d = random_unit(rng);
      }
      Ray ray;
      ray.origin = o.cast<float>();
      ray.direction = d.cast<float>();
      // Truth for the float ray actually cast.
      int face = -1;
      truth.push_back(slab(ray.origin.cast<double>(), ray.direction.cast<double>(), lo, hi, &face));
      faces.push_back(face);
      rays.push_back(ray);
    }
    int hits_seen = 0;
    for (const CastMethod method :
         {CastMethod::kStream, CastMethod::kPacket16, CastMethod::kSingle}) {
      std::vector<Hit> hits(rays.size());
      scene.intersect(rays, hits, CastOptions{method, false});
      for (std::size_t i = 0; i < rays.size(); ++i) {
        if (std::isinf(truth[i])) {
          EXPECT_FALSE(hits[i].valid()) << i;
          EXPECT_TRUE(std::isinf(hits[i].distance));
          continue;
        }
        ++hits_seen;
        ASSERT_TRUE(hits[i].valid()) << i;
        // Float precision at ~10 m: a few ulps of 10 (1 ulp ~ 1e-6).
        EXPECT_NEAR(hits[i].distance, truth[i], 2e-5) << i;
        // Rays grazing an edge may legitimately pick the neighbouring face.
        const Vector3d p =
            rays[i].origin.cast<double>() + truth[i] * rays[i].direction.cast<double>();
        const int face = int(hits[i].triangle) / 2;
        if (face != faces[i]) {
          // Then the entry point lies on an edge of both faces.
          const int k = faces[i] / 2, k2 = face / 2;
          const double on_k = std::min(std::abs(p[k] - lo[k]), std::abs(p[k] - hi[k]));
          const double on_k2 = std::min(std::abs(p[k2] - lo[k2]), std::abs(p[k2] - hi[k2]));
          EXPECT_LT(std::max(on_k, on_k2), 1e-4) << i;
        }
        const auto f = std::size_t(hits[i].triangle);
        EXPECT_EQ(hits[i].texture, mesh.texture[f]);
        EXPECT_EQ(hits[i].surface, mesh.surface[f]);
      }
    }
    EXPECT_GT(hits_seen, 3 * 1000);  // every aimed ray hits, with all three methods
  }
}

TEST(Scene, SingleRayAndMethodsAgree) {
  const Scene scene(box_mesh({-1, -1, -1}, {1, 1, 1}));
  Ray ray;
  ray.origin = {-5.0f, 0.25f, 0.5f};
  ray.direction = {1.0f, 0.0f, 0.0f};
  const Hit hit = scene.intersect(ray);
  ASSERT_TRUE(hit.valid());
  EXPECT_FLOAT_EQ(hit.distance, 4.0f);
  EXPECT_EQ(hit.triangle / 2, 0u);  // the -x face
  // t_max shorter than the hit: no hit.
  ray.t_max = 3.99f;
  EXPECT_FALSE(scene.intersect(ray).valid());
  // Pointing away: no hit.
  ray.t_max = INFINITY;
  ray.direction = {-1.0f, 0.0f, 0.0f};
  EXPECT_FALSE(scene.intersect(ray).valid());
}

TEST(Scene, PlaneHitsMatchAnalyticDistance) {
  // A 200 m square floor at z = 0.3 as two triangles.
  TriangleMesh m;
  m.add_vertex({-100, -100, 0.3});
  m.add_vertex({100, -100, 0.3});
  m.add_vertex({100, 100, 0.3});
  m.add_vertex({-100, 100, 0.3});
  m.add_triangle(0, 1, 2, TextureClass::kSparse, TriangleMesh::kFloor);
  m.add_triangle(0, 2, 3, TextureClass::kSparse, TriangleMesh::kFloor);
  const Scene scene(m);
  std::mt19937_64 rng(3);
  std::vector<Ray> rays(1003);  // not a multiple of 16 or of the stream chunk
  for (Ray& r : rays) {
    Vector3d d = random_unit(rng);
    d.z() = -std::abs(d.z()) - 0.2;  // downwards, steep enough to land inside the square
    r.origin = Vector3f(0.5f, -1.0f, 2.0f);
    r.direction = d.normalized().cast<float>();
  }
  for (const CastMethod method :
       {CastMethod::kStream, CastMethod::kPacket16, CastMethod::kSingle}) {
    std::vector<Hit> hits(rays.size());
    scene.intersect(rays, hits, CastOptions{method, true});
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const double t = (2.0 - 0.3) / -double(rays[i].direction.z());  // (z0 - h) / -d_z
      ASSERT_TRUE(hits[i].valid()) << i;
      EXPECT_NEAR(hits[i].distance, t, 1e-6 * std::max(1.0, t) * 4) << i;
      EXPECT_EQ(hits[i].surface, TriangleMesh::kFloor);
      EXPECT_EQ(hits[i].texture, TextureClass::kSparse);
    }
  }
}

TEST(Scene, OcclusionThroughAWall) {
  const Scene scene(wall_x(5.0, 2.0));
  const Vector3f o(0, 0, 0);
  EXPECT_TRUE(scene.occluded(o, {10, 0, 0}));
  EXPECT_TRUE(scene.occluded({10, 0, 0}, o));     // either direction
  EXPECT_FALSE(scene.occluded(o, {4.9f, 0, 0}));  // stops short
  EXPECT_FALSE(scene.occluded(o, {5.0f, 1, 1}));  // a landmark on the wall sees the origin
  EXPECT_FALSE(scene.occluded(o, {10, 5, 0}));    // passes beside the wall (crosses at y = 2.5)
  EXPECT_FALSE(scene.occluded(o, o));             // degenerate

  // Batched against the analytic truth: blocked iff the segment crosses x = 5
  // with |y|, |z| < 2 there (cases within 1 mm of the wall edge or the wall
  // plane are skipped as ambiguous).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 11.0f), v(-4.0f, 4.0f);
  std::vector<Segment> segments;
  std::vector<std::uint8_t> truth;
  while (segments.size() < 5000) {
    const Segment s{{u(rng), v(rng), v(rng)}, {u(rng), v(rng), v(rng)}};
    const double a = s.from.x() - 5.0, b = s.to.x() - 5.0;
    if (std::abs(a) < 1e-2 || std::abs(b) < 1e-2) continue;
    bool blocked = false;
    if (a * b < 0) {
      const double l = a / (a - b);
      const Eigen::Vector3d p = (s.from + l * (s.to - s.from)).cast<double>();
      const double edge = 2.0 - std::max(std::abs(p.y()), std::abs(p.z()));
      if (std::abs(edge) < 1e-3) continue;
      blocked = edge > 0;
    }
    segments.push_back(s);
    truth.push_back(blocked ? 1 : 0);
  }
  std::vector<std::uint8_t> occluded(segments.size(), 7);
  scene.occluded(segments, occluded);
  int blocked = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_EQ(occluded[i], truth[i]) << i;
    EXPECT_EQ(bool(occluded[i]), scene.occluded(segments[i].from, segments[i].to)) << i;
    blocked += truth[i];
  }
  EXPECT_GT(blocked, 200);
  EXPECT_LT(blocked, 4800);
}

TEST(Scene, EmptyMeshNeverHits) {
  const Scene scene(TriangleMesh{});
  std::vector<Ray> rays(20);
  std::vector<Hit> hits(rays.size());
  scene.intersect(rays, hits);
  for (const Hit& h : hits) EXPECT_FALSE(h.valid());
  EXPECT_FALSE(scene.occluded({0, 0, 0}, {1, 1, 1}));
}

TEST(Scene, RejectsBadInput) {
  TriangleMesh m = wall_x(1.0, 1.0);
  m.triangles.back()[2] = 4;  // only 4 vertices
  EXPECT_THROW(Scene{m}, std::invalid_argument);
  m = wall_x(1.0, 1.0);
  m.texture.pop_back();
  EXPECT_THROW(Scene{m}, std::invalid_argument);
  const Scene scene(wall_x(1.0, 1.0));
  std::vector<Ray> rays(3);
  std::vector<Hit> hits(2);
  EXPECT_THROW(scene.intersect(rays, hits), std::invalid_argument);
}

}  // namespace

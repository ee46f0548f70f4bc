#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/random.h>
#include <mirsplan/surface_distance.h>

#include "tests/support/mesh_fixture.h"

namespace mirsplan {
namespace {

using testing_support::box_mesh;
using testing_support::tube_mesh;

// The exact signed distance to the box [lo, hi].
double box_sdf(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 c = (lo + hi) / 2, e = (hi - lo) / 2;
  const Vec3 q = (p - c).cwiseAbs() - e;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// An independent reference: the nearest point by brute force (the plane of
// each triangle when its projection is inside, else its three edges) and the
// sign by the parity of crossings of a ray.
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

double brute_distance(const TriangleMesh& m, const Vec3& p) {
  double best = INFINITY;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 q = p - n.dot(p - a) * n;
    const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                        (a - c).cross(q - c).dot(n) >= 0;
    best = std::min(best, inside ? std::abs(n.dot(p - a))
                                 : std::min({segment_distance(p, a, b), segment_distance(p, b, c),
                                             segment_distance(p, c, a)}));
  }
  return best;
}

bool inside_by_parity(const TriangleMesh& m, const Vec3& p) {
  const Vec3 d = Vec3(0.5773, 0.5774, 0.5775).normalized();  // off every axis and diagonal
  int crossings = 0;
  for (const auto& t : m.triangles) {  // Möller-Trumbore
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 e1 = b - a, e2 = c - a, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    crossings += e2.dot(q) / det > 0;
  }
  return crossings % 2 == 1;
}

TEST(SurfaceDistance, BoxMatchesItsExactSignedDistance) {
  const Vec3 lo(0, 0, 0), hi(10, 20, 5);
  const SurfaceDistance box(box_mesh(lo, hi));
  Random random(3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(random.uniform(-5, 15), random.uniform(-5, 25), random.uniform(-5, 10));
    ASSERT_NEAR(box(p), box_sdf(p, lo, hi), 1e-9) << p.transpose();
  }
  EXPECT_NEAR(box(Vec3(5, 10, 2.5)), -2.5, 1e-12);  // the centre: 2.5 from the top and bottom
  EXPECT_NEAR(box(Vec3(13, 24, 5)), 5.0, 1e-12);    // beyond an edge: (3, 4, 0)
  EXPECT_EQ(box.triangle_count(), 12u);
}

TEST(SurfaceDistance, InwardFacingMeshIsFlippedFirst) {
  TriangleMesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(4, 4, 4));
  flip_orientation(mesh);
  const SurfaceDistance box(mesh);
  EXPECT_NEAR(box(Vec3(2, 2, 2)), -2.0, 1e-12);
  EXPECT_NEAR(box(Vec3(2, 2, 7)), 3.0, 1e-12);
}

// A curved, non-convex surface of 3,200 triangles: a torus as a closed tube.
TEST(SurfaceDistance, TorusMatchesBruteForceDistanceAndParitySign) {
  const TriangleMesh torus = tube_mesh(
      [](double s) { return Vec3(30 * std::cos(2 * M_PI * s), 30 * std::sin(2 * M_PI * s), 0); },
      8.0, 80, 20, Vec3::UnitZ(), /*loop=*/true);
  const SurfaceDistance distance(torus);
  Random random(5);
  int inside = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(random.uniform(-45, 45), random.uniform(-45, 45), random.uniform(-12, 12));
    const double expected = brute_distance(torus, p) * (inside_by_parity(torus, p) ? -1 : 1);
    inside += expected < 0;
    ASSERT_NEAR(distance(p), expected, 1e-9) << p.transpose();
  }
  EXPECT_GT(inside, 40);  // the sample reaches inside too
}

}  // namespace
}  // namespace mirsplan

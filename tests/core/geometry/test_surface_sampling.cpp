#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include <mirsplan/surface_sampling.h>

namespace mirsplan {
namespace {

// The square [0.3, 99.7]^2 in the plane z = 0.5 (inside 10 x 10 cubes of
// 10 mm), counter-clockwise seen from +z.
TriangleMesh square() {
  TriangleMesh m;
  const double lo = 0.3, hi = 99.7;
  m.vertices = {Vec3(lo, lo, 0.5), Vec3(hi, lo, 0.5), Vec3(hi, hi, 0.5), Vec3(lo, hi, 0.5)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// The cube [0, 40]^3 as 12 triangles, wound inward (clockwise seen from outside).
TriangleMesh inward_cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(Vec3(i & 1 ? 40 : 0, i & 2 ? 40 : 0, i & 4 ? 40 : 0));
  // Outward faces, then flipped.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  flip_orientation(m);
  return m;
}

TEST(SurfaceSampling, OnePointPerCubeTheSurfaceCrossesWithItsNormal) {
  const auto points = sample_surface(square(), 10.0);
  ASSERT_EQ(points.size(), 100u);  // 10 x 10 cubes of 10 mm
  for (std::size_t k = 0; k < points.size(); ++k) {
    const SurfacePoint& p = points[k];
    EXPECT_DOUBLE_EQ(p.point.z(), 0.5);
    EXPECT_NEAR((p.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
    // Ordered by cube: x first, then y; each point inside its own cube.
    const int cx = static_cast<int>(k / 10), cy = static_cast<int>(k % 10);
    EXPECT_GE(p.point.x(), 10.0 * cx);
    EXPECT_LT(p.point.x(), 10.0 * (cx + 1));
    EXPECT_GE(p.point.y(), 10.0 * cy);
    EXPECT_LT(p.point.y(), 10.0 * (cy + 1));
    // Near the middle of its cube's part of the square (a sample every 2.5 mm).
    EXPECT_LT((p.point.head<2>() - Vec3(10.0 * cx + 5, 10.0 * cy + 5, 0).head<2>()).norm(), 2.5);
  }
}

TEST(SurfaceSampling, AClosedMeshWoundInwardGivesOutwardNormals) {
  const auto points = sample_surface(inward_cube(), 10.0);
  ASSERT_FALSE(points.empty());
  int top = 0;
  for (const SurfacePoint& p : points) {
    // Cube centre (20, 20, 20): outward normals point away from it.
    EXPECT_GT(p.normal.dot(p.point - Vec3(20, 20, 20)), 0.0) << p.point.transpose();
    // The top face's cubes away from the sides (a cube at an edge holds
    // samples of both faces and their mean normal).
    if (p.point.z() == 40.0 && p.point.x() >= 10 && p.point.x() < 30 && p.point.y() >= 10 &&
        p.point.y() < 30) {
      ++top;
      EXPECT_NEAR((p.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_GT(top, 0);
}

TEST(SurfaceSampling, ARegionKeepsOnlyPointsWithinItsRadius) {
  const SamplingRegion region{Vec3(50, 50, 0.5), 25.0};
  const auto points = sample_surface(square(), 10.0, region);
  // About pi 25^2 / 10^2 = 20 cubes; every point within the radius.
  EXPECT_GE(points.size(), 16u);
  EXPECT_LE(points.size(), 40u);
  for (const SurfacePoint& p : points) EXPECT_LE((p.point - region.center).norm(), 25.0);
  EXPECT_TRUE(sample_surface(square(), 10.0, SamplingRegion{Vec3(500, 500, 0), 10.0}).empty());
}

TEST(SurfaceSampling, BadInputIsRefused) {
  EXPECT_THROW(sample_surface(square(), 0.0), std::invalid_argument);
  EXPECT_THROW(sample_surface(square(), -1.0), std::invalid_argument);
  EXPECT_THROW(sample_surface(square(), NAN), std::invalid_argument);
  TriangleMesh bad = square();
  bad.triangles.push_back({0, 1, 4});
  EXPECT_THROW(sample_surface(bad, 10.0), std::invalid_argument);
  // Degenerate triangles give nothing.
  TriangleMesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_TRUE(sample_surface(flat, 10.0).empty());
}

}  // namespace
}  // namespace mirsplan

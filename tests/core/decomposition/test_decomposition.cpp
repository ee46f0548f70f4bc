// The convex decomposition on shapes with known answers: convex solids stay
// one exact part; L and U solids need several parts and get them.
#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/convex_hull.h>
#include <mirsplan/decomposition.h>
#include <mirsplan/labelmap.h>

#include "tests/support/mesh_fixture.h"

namespace mirsplan {
namespace {

using testing_support::box_mesh;
using testing_support::sphere_mesh;

// A solid of 10 mm voxels: `rows` from top (high y) to bottom, '#' filled.
TriangleMesh voxel_solid(const std::vector<std::string>& rows, int depth) {
  Labelmap map;
  const auto nx = static_cast<std::int64_t>(rows[0].size());
  const auto ny = static_cast<std::int64_t>(rows.size());
  map.dims = {nx, ny, depth};
  map.voxel_to_world.topLeftCorner<3, 3>() *= 10.0;
  map.labels.assign(static_cast<std::size_t>(nx * ny * depth), 0);
  for (std::int64_t k = 0; k < depth; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i)
        if (rows[static_cast<std::size_t>(ny - 1 - j)][static_cast<std::size_t>(i)] == '#')
          map.labels[static_cast<std::size_t>(i + nx * (j + ny * k))] = 1;
  return label_surface(map, 1);
}

double total_hull_volume(const Decomposition& d) {
  double volume = 0;
  for (const PartSpec& p : d.parts) volume += ConvexHull::build(p.points).volume();
  return volume;
}

TEST(Decomposition, CubeIsOneExactPart) {
  const Decomposition d = decompose(box_mesh({0, 0, 0}, {10, 20, 30}), {});
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_EQ(d.parts[0].points.size(), 8u);
  EXPECT_NEAR(total_hull_volume(d), 6000.0, 1e-9);
  EXPECT_NEAR(d.volume, 6000.0, 1e-9);
  EXPECT_NEAR(d.measured_volume, 6000.0, 1e-6);
  EXPECT_NEAR(d.excess, 0.0, 1e-12);
  EXPECT_NEAR(d.coverage, 1.0, 1e-12);
  EXPECT_EQ(d.open_lines, 0u);
}

TEST(Decomposition, InwardFacingCubeGivesTheSameParts) {
  TriangleMesh inward = box_mesh({0, 0, 0}, {10, 20, 30});
  flip_orientation(inward);
  const Decomposition d = decompose(inward, {});
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_NEAR(d.volume, 6000.0, 1e-9);
  EXPECT_NEAR(d.coverage, 1.0, 1e-12);
}

TEST(Decomposition, SphereIsOnePartWithTheMeshVolume) {
  const TriangleMesh sphere = sphere_mesh(20.0, 3);  // 642 vertices
  const Decomposition d = decompose(sphere, {});
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_EQ(d.parts[0].points.size(), sphere.vertices.size());  // every vertex is on the hull
  EXPECT_NEAR(total_hull_volume(d), signed_volume(sphere), 1e-9 * signed_volume(sphere));
  EXPECT_LT(d.excess, 1e-9);
  EXPECT_NEAR(d.coverage, 1.0, 1e-9);
}

TEST(Decomposition, LShapeNeedsTwoPartsAndCoversIt) {
  const TriangleMesh l = voxel_solid({"#..", "#..", "###"}, 2);  // 5 voxels of 1000 mm³
  ASSERT_NEAR(signed_volume(l), 10000.0, 1e-9);
  const Decomposition one = decompose(l, {1, 0.10, 0.0, 3000});
  EXPECT_EQ(one.parts.size(), 1u);
  // The hull of the L is the 3x3 square less half its 2x2 corner: 700 of 500.
  // The lines sample x and y every resolution mm, so the measure is close, not exact.
  EXPECT_NEAR(one.excess, 0.4, 5e-3);
  const Decomposition d = decompose(l, {32, 0.10, 0.0, 3000});
  EXPECT_GE(d.parts.size(), 2u);
  EXPECT_LE(d.parts.size(), 4u);
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GE(d.coverage, 0.999999);
  EXPECT_GE(total_hull_volume(d), 10000.0 * (1 - 1e-9));
  EXPECT_LE(total_hull_volume(d), 10000.0 * (1 + d.excess) + 1e-6);
}

TEST(Decomposition, UShapeNeedsThreePartsAndTheBudgetIsKept) {
  const TriangleMesh u = voxel_solid({"#.#", "#.#", "###"}, 1);  // 7 voxels
  const Decomposition d = decompose(u, {32, 0.10, 0.0, 3000});
  EXPECT_GE(d.parts.size(), 3u);  // no two convex pieces make a U
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GE(d.coverage, 0.999999);
  const Decomposition capped = decompose(u, {2, 0.0, 0.0, 3000});
  EXPECT_LE(capped.parts.size(), 2u);
  EXPECT_GT(capped.excess, 0.10);
  EXPECT_GE(capped.coverage, 0.999999);
}

TEST(Decomposition, SeparatePiecesOfACellGetOneHullEach) {
  // Two bars side by side with a gap: one cell, two pieces, no empty space wrapped.
  TriangleMesh bars = box_mesh({0, 0, 0}, {10, 40, 10});
  const TriangleMesh other = box_mesh({30, 0, 0}, {40, 40, 10});
  for (const auto& t : other.triangles) bars.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  bars.vertices.insert(bars.vertices.end(), other.vertices.begin(), other.vertices.end());
  const Decomposition d = decompose(bars, {});
  ASSERT_EQ(d.parts.size(), 2u);
  EXPECT_NEAR(total_hull_volume(d), 8000.0, 1e-9);
  EXPECT_NEAR(d.excess, 0.0, 1e-12);
  EXPECT_NEAR(d.coverage, 1.0, 1e-12);
  // With one part allowed, the pieces share it and the gap is wrapped.
  const Decomposition one = decompose(bars, {1, 0.10, 0.0, 3000});
  ASSERT_EQ(one.parts.size(), 1u);
  EXPECT_NEAR(one.excess, 1.0, 1e-9);  // 40 x 40 x 10 around 2 x 4000
}

TEST(Decomposition, FlatOpenOrNonFiniteSurfacesAreRefused) {
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  EXPECT_THROW(decompose(flat, {}), DecompositionError);

  TriangleMesh open = box_mesh({0, 0, 0}, {10, 10, 10});
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);  // no top
  EXPECT_THROW(decompose(open, {}), DecompositionError);

  TriangleMesh bad = box_mesh({0, 0, 0}, {10, 10, 10});
  bad.vertices[3].x() = std::nan("");
  EXPECT_THROW(decompose(bad, {}), DecompositionError);

  EXPECT_THROW(decompose(TriangleMesh{}, {}), DecompositionError);
}

}  // namespace
}  // namespace mirsplan

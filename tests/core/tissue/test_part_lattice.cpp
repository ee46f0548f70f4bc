#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "tissue/part_lattice.h"

namespace mirsplan {
namespace {

ConvexHull box_hull(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(
        Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
  return ConvexHull::build(corners);
}

TEST(PartLattice, ACubesTetrahedraFillItExactlyAndEveryNodeIsSprung) {
  const ConvexHull cube = box_hull(Vec3(0, 0, 0), Vec3(10, 10, 10));
  const PartLattice lattice = build_part_lattice(cube, 2.0, 5.0);
  EXPECT_NEAR(lattice.volume, 1e-6, 1e-18);  // 10 mm cubed, in m^3
  // 5 cells a side: 6^3 corners and 5^3 centres inside; the 25 centres just
  // outside each face are moved onto it, its cells' face centres. On the
  // surface: the corners on the faces (6^3 - 4^3) and those face centres.
  EXPECT_EQ(lattice.network.nodes.size(), static_cast<std::size_t>(216 + 125 + 6 * 25));
  EXPECT_EQ(lattice.surface_nodes, 152 + 150);
  // Two tetrahedra a cell pair's shared-face edge, four edges a face; the
  // pairs inside (3 axes x 4 x 5 x 5) and the 6 x 25 faces on the surface.
  EXPECT_EQ(lattice.tetrahedra, 4 * (3 * 4 * 5 * 5 + 6 * 25));
  std::vector<int> degree(lattice.network.nodes.size(), 0);
  std::set<std::array<int, 2>> unique;
  for (const auto& s : lattice.network.springs) {
    EXPECT_LT(s[0], s[1]);
    EXPECT_TRUE(unique.insert(s).second);
    ++degree[s[0]], ++degree[s[1]];
  }
  for (std::size_t i = 0; i < degree.size(); ++i) EXPECT_GE(degree[i], 3) << i;
  // The edges of a cubic cell (2 mm) and from a centre to its corners (√3 mm)
  // or to a neighbour's centre (2 mm); from a face centre to the cell's centre, 1 mm.
  for (const auto& s : lattice.network.springs) {
    const double length = (lattice.network.nodes[s[0]] - lattice.network.nodes[s[1]]).norm() * 1e3;
    EXPECT_TRUE(std::abs(length - 2) < 1e-9 || std::abs(length - std::sqrt(3.0)) < 1e-9 ||
                std::abs(length - 1) < 1e-9 || std::abs(length - std::sqrt(2.0)) < 1e-9)
        << length;
  }
  for (const Vec3& p : lattice.network.nodes)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] >= -1e-15 && p[k] <= 1e-2 + 1e-15);
  EXPECT_EQ(lattice.network.stiffness, 5.0);
}

TEST(PartLattice, TheSameHullGivesTheSameLattice) {
  const ConvexHull cube = box_hull(Vec3(-3, 0, 1), Vec3(4, 6, 9));
  const PartLattice a = build_part_lattice(cube, 1.5, 1.0), b = build_part_lattice(cube, 1.5, 1.0);
  EXPECT_EQ(a.network.nodes, b.network.nodes);
  EXPECT_EQ(a.network.springs, b.network.springs);
  EXPECT_NEAR(a.volume, 7 * 6 * 8 * 1e-9, 1e-18);
  EXPECT_THROW(build_part_lattice(cube, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

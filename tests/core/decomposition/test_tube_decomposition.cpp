// The tube decomposition on shapes with known answers: a straight cylinder
// is one convex segment per length step; a torus and a helix become chains
// that follow their centrelines in order; tubes that touch stay apart; a
// labelmap of a tube gives the chain its mesh gives.
#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include <mirsplan/convex_hull.h>
#include <mirsplan/decomposition.h>
#include <mirsplan/labelmap.h>

#include "tests/support/mesh_fixture.h"

namespace mirsplan {
namespace {

using testing_support::tube_mesh;

DecompositionOptions tube(double segment_length, double max_excess = 0.10) {
  DecompositionOptions o;
  o.shape = OrganShape::tube;
  o.segment_length = segment_length;
  o.max_excess = max_excess;
  return o;
}

Vec3 centroid(const PartSpec& part) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : part.points) c += p;
  return c / static_cast<double>(part.points.size());
}

// The centre of mass of a part's hull (its vertices' mean weighs dense
// patches of surface more).
Vec3 hull_centroid(const PartSpec& part) {
  const ConvexHull hull = ConvexHull::build(part.points);
  const Vec3 o = centroid(part);
  Vec3 sum = Vec3::Zero();
  double volume = 0;
  for (const HullFacet& f : hull.facets()) {
    const Vec3& a = hull.vertices()[f.vertices[0]];
    const Vec3& b = hull.vertices()[f.vertices[1]];
    const Vec3& c = hull.vertices()[f.vertices[2]];
    const double v = std::abs((a - o).dot((b - o).cross(c - o))) / 6.0;
    sum += v * (o + a + b + c) / 4.0;
    volume += v;
  }
  return sum / volume;
}

// The turn (radians, in (-pi, pi]) from angle a to angle b.
double turn(double a, double b) { return std::remainder(b - a, 2 * M_PI); }

TriangleMesh cylinder(double radius, double length) {
  return tube_mesh([=](double s) { return Vec3(s * length, 0, 0); }, radius, 50, 48, Vec3::UnitZ());
}

TEST(TubeDecomposition, StraightCylinderIsOneSegmentPerLengthStep) {
  const Decomposition d = decompose(cylinder(10, 100), tube(20));
  EXPECT_EQ(d.shape, OrganShape::tube);
  ASSERT_EQ(d.parts.size(), 5u);
  EXPECT_LT(d.excess, 0.02);
  EXPECT_GT(d.coverage, 0.999);
  EXPECT_NEAR(d.centreline_length, 100.0, 5.0);
  // In order along the axis, each part about one step long.
  for (std::size_t k = 0; k < d.parts.size(); ++k) {
    Box b = Box::empty();
    for (const Vec3& p : d.parts[k].points) b.extend(p);
    EXPECT_NEAR(b.extent().x(), 20.0, 6.0) << "part " << k;
    if (k > 0) {
      EXPECT_GT(std::abs(centroid(d.parts[k]).x() - centroid(d.parts[0]).x()),
                std::abs(centroid(d.parts[k - 1]).x() - centroid(d.parts[0]).x()));
    }
  }
}

TEST(TubeDecomposition, TorusIsAChainAroundTheRing) {
  const double R = 50, r = 8;
  const TriangleMesh torus = tube_mesh(
      [=](double s) { return Vec3(R * std::cos(2 * M_PI * s), R * std::sin(2 * M_PI * s), 0); }, r,
      120, 24, Vec3::UnitZ(), true);
  const Decomposition d = decompose(torus, tube(0));
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GT(d.coverage, 0.999);
  ASSERT_GE(d.parts.size(), 12u);
  EXPECT_NEAR(d.centreline_length, 2 * M_PI * R, 0.06 * 2 * M_PI * R);
  // Every step of the chain turns the same way by a short angle (but one,
  // where the ring was opened and two parts lie side by side); the chain
  // goes once around.
  std::vector<double> steps;
  for (std::size_t k = 1; k < d.parts.size(); ++k) {
    const Vec3 a = centroid(d.parts[k - 1]), b = centroid(d.parts[k]);
    steps.push_back(turn(std::atan2(a.y(), a.x()), std::atan2(b.y(), b.x())));
  }
  double around = 0;
  for (double step : steps) around += step;
  const double way = around > 0 ? 1 : -1;
  around = std::abs(around);
  int back = 0;  // where the ring was opened, parts lie side by side
  for (std::size_t k = 0; k < steps.size(); ++k) {
    back += steps[k] * way < -0.01 ? 1 : 0;
    EXPECT_LT(std::abs(steps[k]), M_PI / 4) << "step " << k;
  }
  EXPECT_LE(back, 1);
  EXPECT_NEAR(around, 2 * M_PI, 2 * M_PI / 6);
}

TEST(TubeDecomposition, HelixIsAChainAlongIt) {
  const double radius = 30, pitch = 30, turns = 3;
  const TriangleMesh helix = tube_mesh(
      [=](double s) {
        const double a = 2 * M_PI * turns * s;
        return Vec3(radius * std::cos(a), radius * std::sin(a), pitch * turns * s);
      },
      6, 240, 20, Vec3::UnitZ());
  const Decomposition d = decompose(helix, tube(0));
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GT(d.coverage, 0.999);
  EXPECT_GT(d.coverage_between_lines, 0.999);
  const double length = turns * std::hypot(2 * M_PI * radius, pitch);
  EXPECT_NEAR(d.centreline_length, length, 0.05 * length);
  // From one end to the other: height moves one way, a short step at a time.
  const double direction = centroid(d.parts.back()).z() - centroid(d.parts.front()).z();
  EXPECT_GT(std::abs(direction), 0.8 * pitch * turns);
  for (std::size_t k = 1; k < d.parts.size(); ++k) {
    const Vec3 a = centroid(d.parts[k - 1]), b = centroid(d.parts[k]);
    EXPECT_GE((b.z() - a.z()) * direction, -0.5) << "part " << k;
    EXPECT_LT((b - a).norm(), 25.0) << "part " << k;
  }
}

// Two meshes in one: the parts of each must keep to it.
TriangleMesh joined(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int offset = static_cast<int>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

TEST(TubeDecomposition, TouchingTubesStayTwoChains) {
  // Axes 10 mm apart, radius 5: the walls touch along a line.
  const TriangleMesh a =
      tube_mesh([](double s) { return Vec3(100 * s, 0, 0); }, 5, 40, 24, Vec3::UnitY());
  const TriangleMesh b =
      tube_mesh([](double s) { return Vec3(100 * s, 10, 0); }, 5, 40, 24, Vec3::UnitY());
  const Decomposition d = decompose(joined(a, b), tube(10));
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GT(d.coverage, 0.999);
  int low = 0, high = 0;
  for (const PartSpec& part : d.parts) {
    Box box = Box::empty();
    for (const Vec3& p : part.points) box.extend(p);
    EXPECT_TRUE(box.max.y() <= 5 + 1e-6 || box.min.y() >= 5 - 1e-6)
        << "a part spans both tubes: y " << box.min.y() << " to " << box.max.y();
    (box.max.y() <= 5 + 1e-6 ? low : high) += 1;
  }
  EXPECT_EQ(low, 10);
  EXPECT_EQ(high, 10);
}

TEST(TubeDecomposition, HairpinLegsThatTouchStaySeparate) {
  // One tube folded back on itself: legs 10.5 mm apart, radius 5.
  const double r = 5, half_gap = 5.25, leg = 80;
  const double bend = M_PI * half_gap, total = 2 * leg + bend;
  const TriangleMesh hairpin = tube_mesh(
      [=](double s) {
        const double t = s * total;
        if (t < leg) return Vec3(t, -half_gap, 0);
        if (t > leg + bend) return Vec3(leg - (t - leg - bend), half_gap, 0);
        const double a = (t - leg) / half_gap - M_PI / 2;
        return Vec3(leg + half_gap * std::cos(a), half_gap * std::sin(a), 0);
      },
      r, 200, 24, Vec3::UnitZ());
  const Decomposition d = decompose(hairpin, tube(10));
  EXPECT_LE(d.excess, 0.10);
  EXPECT_GT(d.coverage, 0.999);
  for (const PartSpec& part : d.parts) {
    Box box = Box::empty();
    for (const Vec3& p : part.points) box.extend(p);
    if (box.max.x() < leg - 2 * r) {  // along the straight legs
      EXPECT_TRUE(box.max.y() <= 0.25 + 1e-6 || box.min.y() >= -0.25 - 1e-6)
          << "a part spans both legs at x " << box.min.x() << " to " << box.max.x();
    }
  }
}

TEST(TubeDecomposition, LabelmapOfATubeGivesTheChainOfItsMesh) {
  // A quarter ring of radius 40 around the z axis, tube radius 6, as a mesh
  // and as 1 mm voxels.
  const double R = 40, r = 6;
  auto arc = [=](double s) {
    return Vec3(R * std::cos(0.5 * M_PI * s), R * std::sin(0.5 * M_PI * s), 0);
  };
  const TriangleMesh mesh = tube_mesh(arc, r, 90, 32, Vec3::UnitZ());
  Labelmap map;
  map.dims = {60, 60, 20};
  map.voxel_to_world.block<3, 1>(0, 3) = Vec3(-5, -5, -10);
  map.labels.assign(60 * 60 * 20, 0);
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 60; ++j)
      for (int i = 0; i < 60; ++i) {
        const Vec3 p(i - 5.0, j - 5.0, k - 10.0);
        const double a = std::atan2(p.y(), p.x());
        const double ring = std::hypot(std::hypot(p.x(), p.y()) - R, p.z());
        const bool inside = a >= 0 && a <= 0.5 * M_PI && ring <= r;
        map.labels[static_cast<std::size_t>(i + 60 * (j + 60 * k))] = inside ? 1 : 0;
      }
  const double segment = 9.8;  // the arc is about 69 mm from end to end (rim to rim): 7 segments
  const Decomposition from_mesh = decompose(mesh, tube(segment, 1.0));
  const Decomposition from_labels = decompose(label_surface(map, 1), tube(segment, 1.0));
  ASSERT_EQ(from_mesh.parts.size(), 7u);
  ASSERT_EQ(from_labels.parts.size(), from_mesh.parts.size());
  EXPECT_NEAR(from_labels.centreline_length, from_mesh.centreline_length, 2.0);
  // Both chains follow one line: each labelmap part's centroid lies within a
  // voxel of the polyline through the mesh parts' centroids.
  std::vector<Vec3> line;
  for (const PartSpec& part : from_mesh.parts) line.push_back(hull_centroid(part));
  for (std::size_t k = 0; k < from_labels.parts.size(); ++k) {
    const Vec3 c = hull_centroid(from_labels.parts[k]);
    double nearest = INFINITY;
    for (std::size_t m = 0; m + 1 < line.size(); ++m) {
      const Vec3 d = line[m + 1] - line[m];
      const double t = std::clamp((c - line[m]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (line[m] + t * d - c).norm());
    }
    EXPECT_LT(nearest, 1.0) << "part " << k;
  }
}

// A straight pipe along x: an outer wall of radius `outer`, an inner wall
// of radius `inner` facing the lumen, joined by annular ends.
TriangleMesh pipe(double length, double outer, double inner, int rings, int sides) {
  TriangleMesh m;
  for (double radius : {outer, inner})
    for (int r = 0; r <= rings; ++r)
      for (int k = 0; k < sides; ++k) {
        const double a = 2 * M_PI * k / sides;
        m.vertices.emplace_back(length * r / rings, radius * std::cos(a), radius * std::sin(a));
      }
  auto at = [&](int wall, int r, int k) { return (wall * (rings + 1) + r) * sides + k % sides; };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < sides; ++k) {
      m.triangles.push_back({at(0, r, k), at(0, r + 1, k + 1), at(0, r + 1, k)});
      m.triangles.push_back({at(0, r, k), at(0, r, k + 1), at(0, r + 1, k + 1)});
      m.triangles.push_back({at(1, r, k), at(1, r + 1, k), at(1, r + 1, k + 1)});
      m.triangles.push_back({at(1, r, k), at(1, r + 1, k + 1), at(1, r, k + 1)});
    }
  for (int k = 0; k < sides; ++k) {
    m.triangles.push_back({at(0, 0, k), at(1, 0, k), at(1, 0, k + 1)});
    m.triangles.push_back({at(0, 0, k), at(1, 0, k + 1), at(0, 0, k + 1)});
    m.triangles.push_back({at(0, rings, k), at(1, rings, k + 1), at(1, rings, k)});
    m.triangles.push_back({at(0, rings, k), at(0, rings, k + 1), at(1, rings, k + 1)});
  }
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

TEST(TubeDecomposition, AHollowTubesLumenIsPartOfTheOrgan) {
  const double length = 120, outer = 10, inner = 7;
  const TriangleMesh m = pipe(length, outer, inner, 60, 48);
  const double wall = signed_volume(m);
  EXPECT_NEAR(wall, M_PI * (outer * outer - inner * inner) * length, 0.01 * wall);
  const Decomposition d = decompose(m, tube(0));
  // The lumen is measured and counted as organ: the chain of convex lengths
  // fits the filled tube.
  // The 48-gon's area, not the circle's.
  const double lumen = 24 * std::sin(2 * M_PI / 48) * inner * inner * length;
  EXPECT_NEAR(d.lumen_volume, lumen, 0.05 * lumen);
  EXPECT_NEAR(d.measured_volume, wall + lumen, 0.03 * (wall + lumen));
  EXPECT_LT(d.excess, 0.02);
  EXPECT_GT(d.coverage, 0.999);
  EXPECT_NEAR(d.centreline_length, length, 0.05 * length);
  // A solid tube has none.
  EXPECT_EQ(decompose(cylinder(10, 100), tube(20)).lumen_volume, 0.0);
}

TEST(TubeDecomposition, SlendernessTellsTubesFromSolids) {
  EXPECT_NEAR(slenderness(testing_support::sphere_mesh(20, 4)), 1.0, 0.02);
  // 2 l / (9 r) for a long cylinder (its caps add a little).
  EXPECT_NEAR(slenderness(cylinder(2, 200)), 2 * 200 / (9 * 2.0), 1.5);
  EXPECT_LT(slenderness(testing_support::box_mesh({0, 0, 0}, {10, 20, 30})), kTubeSlenderness);
  EXPECT_GT(slenderness(cylinder(2, 200)), kTubeSlenderness);
}

TEST(TubeDecomposition, PartBudgetDefaultsByShape) {
  DecompositionOptions o;
  EXPECT_EQ(part_budget(o, OrganShape::solid), 32);
  EXPECT_EQ(part_budget(o, OrganShape::tube), 1024);
  o.max_parts = 7;
  EXPECT_EQ(part_budget(o, OrganShape::tube), 7);
}

TEST(TubeDecomposition, TheBudgetIsKept) {
  const Decomposition d = decompose(cylinder(10, 100), [] {
    DecompositionOptions o = tube(5);
    o.max_parts = 4;
    return o;
  }());
  EXPECT_LE(d.parts.size(), 4u);
  EXPECT_GT(d.coverage, 0.999);
}

}  // namespace
}  // namespace mirsplan

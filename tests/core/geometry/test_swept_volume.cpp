// The probe's swept volume (swept_volume.h): the exact signed distance of one
// pose, the mesh's closure and orientation, and its enclosed volume against
// the analytic swept volume of a straight path.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include <gtest/gtest.h>

#include <mirsplan/bezier.h>
#include <mirsplan/random.h>
#include <mirsplan/swept_volume.h>

namespace mirsplan {
namespace {

ProbeSpec probe_of(ProbeShape shape, int sides = 10, double radius = 2.5) {
  ProbeSpec spec;
  spec.shape = shape;
  spec.sides = sides;
  spec.radius = radius;
  return spec;
}

// The distance from p to the prism's surface by brute force: its caps and
// sides as triangles, each point's nearest point on each triangle (Ericson's
// closest-point test).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double prism_surface_distance(const ProbePose& pose, const Vec3& p) {
  const int n = pose.vertex_count() / 2;
  double best = INFINITY;
  const auto triangle = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    best = std::min(best, (p - closest_on_triangle(p, a, b, c)).norm());
  };
  for (int k = 0; k < n; ++k) {
    const int next = (k + 1) % n;
    triangle(pose.entry(), pose.vertex(k), pose.vertex(next));
    triangle(pose.tip(), pose.vertex(n + k), pose.vertex(n + next));
    triangle(pose.vertex(k), pose.vertex(next), pose.vertex(n + next));
    triangle(pose.vertex(k), pose.vertex(n + next), pose.vertex(n + k));
  }
  return best;
}

TEST(ProbeSignedDistance, PrismIsTheDistanceToItsSurfaceSignedByInside) {
  Random random(3);
  for (int sides : {3, 4, 10, 64}) {
    const ProbePose pose(probe_of(ProbeShape::prism, sides), Vec3(1, -2, 3), Vec3(20, 5, -7));
    for (int i = 0; i < 400; ++i) {
      const Vec3 p = pose.center() + Vec3(random.uniform(-16, 16), random.uniform(-16, 16),
                                          random.uniform(-16, 16));
      const double f = probe_signed_distance(pose, p);
      EXPECT_NEAR(std::abs(f), prism_surface_distance(pose, p), 1e-9) << sides << " sides";
      // Inside exactly when p is between the caps and behind every side plane.
      const double t = (p - pose.entry()).dot(pose.axis());
      bool inside = t > 0 && t < pose.length();
      for (int k = 0; k < sides && inside; ++k) {
        const Vec3 a = pose.vertex(k), b = pose.vertex((k + 1) % sides);
        const Vec3 m = 0.5 * (a + b) - pose.entry();
        const Vec3 outward = m - m.dot(pose.axis()) * pose.axis();
        inside = outward.dot(p - a) < 0;
      }
      EXPECT_EQ(f < 0, inside) << sides << " sides";
    }
  }
}

TEST(ProbeSignedDistance, CylinderAndCapsuleAtKnownPoints) {
  const Vec3 e(0, 0, 0), t(0, 0, 10);
  const ProbePose cylinder(probe_of(ProbeShape::cylinder), e, t);
  const ProbePose capsule(probe_of(ProbeShape::capsule), e, t);
  EXPECT_NEAR(probe_signed_distance(cylinder, Vec3(0, 0, 5)), -2.5, 1e-12);  // the side is nearest
  EXPECT_NEAR(probe_signed_distance(cylinder, Vec3(0, 0, 1)), -1.0, 1e-12);  // the cap is
  EXPECT_NEAR(probe_signed_distance(cylinder, Vec3(5.5, 0, 5)), 3.0, 1e-12);
  EXPECT_NEAR(probe_signed_distance(cylinder, Vec3(0, 0, 14)), 4.0, 1e-12);
  EXPECT_NEAR(probe_signed_distance(cylinder, Vec3(5.5, 0, 14)), 5.0, 1e-12);  // off the rim: 3-4-5
  EXPECT_NEAR(probe_signed_distance(capsule, Vec3(0, 0, 14)), 1.5, 1e-12);
  EXPECT_NEAR(probe_signed_distance(capsule, Vec3(3, 0, -4)), 2.5, 1e-12);
  EXPECT_NEAR(probe_signed_distance(capsule, Vec3(1, 0, 5)), -1.5, 1e-12);
}

TEST(SweepTips, ConsecutiveTipsAreWithinTheSpacingAndTheEndsExact) {
  const std::vector<Vec3> control_points{Vec3(0, 0, 0), Vec3(40, 80, 0), Vec3(-30, 10, 50),
                                         Vec3(10.5, -3.25, 7)};
  const std::vector<Vec3> tips = sweep_tips(control_points, 0.5);
  EXPECT_EQ(tips.front(), control_points.front());
  EXPECT_EQ(tips.back(), control_points.back());
  for (std::size_t i = 1; i < tips.size(); ++i) EXPECT_LE((tips[i] - tips[i - 1]).norm(), 0.5);
  EXPECT_LT(tips.size(), 1000u);
}

// Every directed edge once and its reverse once: closed, and the triangles
// consistently oriented.
void expect_closed_and_oriented(const TriangleMesh& mesh) {
  const auto key = [](int a, int b) {
    return std::uint64_t(std::uint32_t(a)) << 32 | std::uint32_t(b);
  };
  std::unordered_map<std::uint64_t, int> uses;
  int bad = 0;
  for (const auto& t : mesh.triangles) {
    bad += t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    for (int k = 0; k < 3; ++k) ++uses[key(t[k], t[(k + 1) % 3])];
  }
  for (const auto& [edge, count] : uses) {
    const auto reverse = uses.find(key(int(edge & 0xffffffffu), int(edge >> 32)));
    bad += count != 1 || reverse == uses.end() || reverse->second != 1;
  }
  EXPECT_EQ(bad, 0) << "of " << uses.size() << " directed edges";
}

// The analytic volume of one pose of length L: the swept volume of a
// straight path that runs away from the entry point along its own line,
// where every pose lies inside the last one.
double pose_volume(const ProbeSpec& probe, double length) {
  const double r = probe.radius;
  switch (probe.shape) {
    case ProbeShape::prism:
      return 0.5 * probe.sides * r * r * std::sin(2 * M_PI / probe.sides) * length;
    case ProbeShape::cylinder:
      return M_PI * r * r * length;
    case ProbeShape::capsule:
      return M_PI * r * r * length + 4.0 / 3.0 * M_PI * r * r * r;
  }
  return 0;
}

// The tolerance of the tessellation. The mesh is the zero set of the linear
// interpolant of the exact distance f over tetrahedra of diameter sqrt(3) h.
// (1) Where f is smooth, the interpolant is off by at most M R^2 / 2, with
// R = sqrt(3) h / 2 the tetrahedron's enclosing radius and M = 1/r the
// curvature of f on a surface of radius r: the surface moves by at most
// 3 h^2 / (8 r), over the curved area. (2) Flat faces are exact (f is linear
// there). (3) A crease of exterior angle theta (a rim, an edge of the prism)
// loses at most the corner a chord cuts off it with legs of sqrt(3) h,
// (3/2) h^2 sin(theta) a unit of its length.
double volume_tolerance(const ProbeSpec& probe, double length, double h) {
  const double r = probe.radius;
  const double per_length = 1.5 * h * h;  // a 90° crease
  switch (probe.shape) {
    case ProbeShape::cylinder:
      return 2 * M_PI * r * length * 3 * h * h / (8 * r) + 2 * (2 * M_PI * r) * per_length;
    case ProbeShape::capsule:
      return (2 * M_PI * r * length + 4 * M_PI * r * r) * 3 * h * h / (8 * r);
    case ProbeShape::prism: {
      const double rim = probe.sides * 2 * r * std::sin(M_PI / probe.sides);
      return 2 * rim * per_length +
             probe.sides * length * per_length * std::sin(2 * M_PI / probe.sides);
    }
  }
  return 0;
}

struct StraightCase {
  ProbeShape shape;
  int sides;
};

class StraightPath : public ::testing::TestWithParam<StraightCase> {};

TEST_P(StraightPath, EnclosesTheAnalyticVolumeWithinTheTessellationTolerance) {
  const ProbeSpec probe = probe_of(GetParam().shape, GetParam().sides);
  // Off the grid's axes, so no face lies along grid planes.
  const Vec3 entry(3.1, -7.3, 11.9);
  const Vec3 direction = Vec3(2, -1, 2).normalized();
  const double length = 30.0;
  const std::vector<Vec3> control_points{entry + 10.0 * direction, entry + length * direction};
  const double exact = pose_volume(probe, length);
  double previous_error = INFINITY;
  for (double h : {0.5, 0.25}) {
    const TriangleMesh mesh = swept_volume(probe, entry, sweep_tips(control_points, h), h);
    expect_closed_and_oriented(mesh);
    const double volume = signed_volume(mesh);
    const double tolerance = volume_tolerance(probe, length, h);
    EXPECT_NEAR(volume, exact, tolerance) << "h " << h << ", tolerance " << tolerance;
    // One pose is convex, so is f, and the interpolant lies above it: the
    // mesh is inside the body.
    EXPECT_LE(volume, exact) << "h " << h;
    // Second order: halving the cell cuts the error by well over half.
    const double error = std::abs(volume - exact);
    EXPECT_LT(error, 0.5 * previous_error) << "h " << h;
    previous_error = error;
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, StraightPath,
                         ::testing::Values(StraightCase{ProbeShape::cylinder, 10},
                                           StraightCase{ProbeShape::capsule, 10},
                                           StraightCase{ProbeShape::prism, 10},
                                           StraightCase{ProbeShape::prism, 4}));

TEST(SweptVolume, CurvedPathIsClosedAndItsVerticesLieOnTheUnionsSurface) {
  const ProbeSpec probe = probe_of(ProbeShape::prism);
  const Vec3 entry(0, 0, 0);
  const std::vector<Vec3> control_points{Vec3(5, 5, 30), Vec3(40, -10, 60), Vec3(-20, 30, 90),
                                         Vec3(10, 20, 100)};
  const double h = default_sweep_cell(probe);
  const std::vector<Vec3> tips = sweep_tips(control_points, 2 * h);
  const TriangleMesh mesh = swept_volume(probe, entry, tips, h);
  expect_closed_and_oriented(mesh);
  // More than any one pose, less than all of them apart.
  double largest = 0, sum = 0;
  for (const Vec3& tip : tips) {
    const double v = pose_volume(probe, (tip - entry).norm());
    largest = std::max(largest, v), sum += v;
  }
  const double volume = signed_volume(mesh);
  EXPECT_GT(volume, largest);
  EXPECT_LT(volume, sum);
  // Each vertex interpolates the union's distance along one grid edge: it
  // lies within a fraction of a cell of the exact surface (3 h^2 / (8 r) =
  // 0.075 h on the smooth sides; more in the creases where two consecutive
  // poses meet, which the interpolation rounds off: 0.29 h measured).
  double worst = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 61) {
    double f = INFINITY;
    for (const Vec3& tip : tips)
      f = std::min(f, probe_signed_distance(ProbePose(probe, entry, tip), mesh.vertices[i]));
    worst = std::max(worst, std::abs(f));
  }
  EXPECT_LT(worst, 0.4 * h);
}

TEST(SweptVolume, SameInputSameMesh) {
  const ProbeSpec probe = probe_of(ProbeShape::cylinder);
  const std::vector<Vec3> tips =
      sweep_tips({Vec3(1, 2, 30), Vec3(20, 2, 40), Vec3(5, -8, 60)}, 0.5);
  const TriangleMesh a = swept_volume(probe, Vec3::Zero(), tips, 0.5);
  const TriangleMesh b = swept_volume(probe, Vec3::Zero(), tips, 0.5);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertices, b.vertices);
}

TEST(SweptVolume, RefusesACellThatIsNotAPositiveLength) {
  const ProbeSpec probe = probe_of(ProbeShape::prism);
  for (double cell : {0.0, -1.0, double(NAN)})
    EXPECT_THROW(swept_volume(probe, Vec3::Zero(), {Vec3(0, 0, 10)}, cell), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

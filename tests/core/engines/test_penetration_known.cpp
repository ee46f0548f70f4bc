// Penetration depth on cases whose answer is known by hand: a probe pushed
// into the box [-10, 10]^3 along an axis, disjoint and touching poses, and a
// sampled sphere. D = A ⊖ B of a probe along x and the box is the product of
// an x-interval and the 2-D sum (probe section) ⊕ (square [-10, 10]^2), so its
// distance to the origin is the smaller of the x-interval's (backing out) and
// the 2-D sum's (sideways), the latter the least support over the facet
// normals of the square (±y, ±z) and of the probe's cross-section.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/penetration.h>
#include <mirsplan/probe.h>
#include <mirsplan/reference_depth.h>
#include <mirsplan/scene.h>

#include "engines/engines.h"
#include "tests/support/point_clouds.h"

namespace mirsplan {
namespace {

Part make_part(const std::vector<Vec3>& points) {
  SceneSpec spec;
  spec.name = "known";
  ObjectSpec object;
  object.name = "part";
  object.parts.push_back(PartSpec{points});
  spec.objects.push_back(object);
  return Scene::build(spec).objects()[0].parts[0];
}

// The 8 corners of [-h, h]^3.
std::vector<Vec3> box_corners(double h) {
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  return points;
}

// An n x n grid on each face of [-h, h]^3: many coplanar points, the hull the same box.
std::vector<Vec3> box_surface(double h, int n) {
  std::vector<Vec3> points;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-h, h})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          Vec3 p;
          p[axis] = side;
          p[(axis + 1) % 3] = -h + 2 * h * i / (n - 1);
          p[(axis + 2) % 3] = -h + 2 * h * j / (n - 1);
          points.push_back(p);
        }
  return points;
}

using test::fibonacci_sphere;

ProbeSpec prism(int sides, double radius) { return ProbeSpec{ProbeShape::prism, sides, radius}; }
ProbeSpec cylinder(double radius) { return ProbeSpec{ProbeShape::cylinder, 10, radius}; }
ProbeSpec capsule(double radius) { return ProbeSpec{ProbeShape::capsule, 10, radius}; }

std::vector<Vec3> prism_vertices(const ProbePose& pose) {
  std::vector<Vec3> v;
  for (int i = 0; i < pose.vertex_count(); ++i) v.push_back(pose.vertex(i));
  return v;
}

struct KnownCase {
  std::string label;
  ProbeSpec spec;
  Vec3 entry, tip;
  double depth;
  Vec3 normal;  // the probe's unique escape direction; zero when there are several
};

std::string describe(const KnownCase& c, const char* engine) {
  std::ostringstream out;
  out << c.label << " [" << engine << ", " << probe_shape_name(c.spec.shape) << " sides "
      << c.spec.sides << " r " << c.spec.radius << ", entry " << c.entry.transpose() << ", tip "
      << c.tip.transpose() << "]";
  return out.str();
}

// Checks every engine that is exact and supports the shape; the depth within
// `tolerance`, the normal (when unique) within 1e-6, and that moving the probe
// by depth along the engine's normal (plus 1e-4) separates it.
void check_cases(const std::vector<KnownCase>& cases, const Part& part, double tolerance) {
  const auto exact = make_engine("exact");
  for (const std::string& name : engine_names()) {
    const auto engine = make_engine(name);
    if (!engine->exact()) continue;
    for (const KnownCase& c : cases) {
      if (!engine->supports(c.spec.shape)) continue;
      SCOPED_TRACE(describe(c, engine->name()));
      const ProbePose pose(c.spec, c.entry, c.tip);
      const PenetrationResult r = engine->penetration_depth(pose, part);
      if (c.depth == 0.0) {
        EXPECT_LT(r.depth, 1e-6);
        continue;
      }
      EXPECT_NEAR(r.depth, c.depth, tolerance);
      EXPECT_TRUE(r.intersecting);
      ASSERT_NEAR(r.normal.norm(), 1.0, 1e-9);
      if (c.normal != Vec3::Zero()) {
        EXPECT_LT((r.normal - c.normal).norm(), 1e-6) << r.normal.transpose();
      }
      const Vec3 move = (r.depth + 1e-4) * r.normal;
      const ProbePose moved(c.spec, c.entry + move, c.tip + move);
      EXPECT_LT(exact->penetration_depth(moved, part).depth, 1e-9)
          << "normal " << r.normal.transpose();
    }
  }
}

const double kR = 2.5;
const double kDecagonSide = kR * std::cos(M_PI / 10);  // decagon's support across its edge normal

// Prisms, axis along x, y or z. For axis x the cap frame is u = y, v = z; for
// y it is u = x, v = -z; for z it is u = x, v = y (docs/model.md item 2), so
// the decagon has vertices along ±u and edges facing ±v.
std::vector<KnownCase> prism_cases() {
  const ProbeSpec p = prism(10, kR);
  return {
      {"shallow along +x", p, {-50, 0, 0}, {-7, 0, 0}, 3.0, {-1, 0, 0}},
      {"shallow along -x", p, {50, 0, 0}, {7, 0, 0}, 3.0, {1, 0, 0}},
      {"shallow along +y", p, {0, -50, 0}, {0, -7, 0}, 3.0, {0, -1, 0}},
      {"shallow along -z", p, {0, 0, 50}, {0, 0, 8.5}, 1.5, {0, 0, 1}},
      {"shallow, off-centre", p, {-50, 1, 2}, {-9.25, 1, 2}, 0.75, {-1, 0, 0}},
      // Sideways, +y: the lowest vertex (-u) at y = 9 - r has to reach y = 10.
      {"off-centre: sideways is cheaper", p, {-50, 9, 0}, {-5, 9, 0}, 1.0 + kR, {0, 1, 0}},
      {"off-centre along y, sideways in x", p, {-9, -50, 0}, {-9, -4, 0}, 1.0 + kR, {-1, 0, 0}},
      // Through the box: backing out costs 60, sideways 10 + the section's least
      // support over the square's normals: across the decagon's edges (±v).
      {"through along x", p, {-50, 0, 0}, {50, 0, 0}, 10 + kDecagonSide, Vec3::Zero()},
      {"through along y", p, {0, -50, 0}, {0, 50, 0}, 10 + kDecagonSide, Vec3::Zero()},
      {"through along z", p, {0, 0, 50}, {0, 0, -50}, 10 + kDecagonSide, Vec3::Zero()},
      {"through along x, off-centre in z", p, {-50, 0, 4}, {50, 0, 4}, 6 + kDecagonSide, {0, 0, 1}},
      {"disjoint: short of the face", p, {-50, 0, 0}, {-11, 0, 0}, 0.0, Vec3::Zero()},
      {"disjoint: alongside",
       p,
       {-50, 10 + kR + 0.5, 0},
       {50, 10 + kR + 0.5, 0},
       0.0,
       Vec3::Zero()},
      {"disjoint: beside the face",
       p,
       {-50, 0, 10 + kR + 0.1},
       {-5, 0, 10 + kR + 0.1},
       0.0,
       Vec3::Zero()},
      {"touching: cap on the face", p, {-50, 0, 0}, {-10, 0, 0}, 0.0, Vec3::Zero()},
      {"touching: vertex edge along the face",
       p,
       {-50, 10 + kR, 0},
       {50, 10 + kR, 0},
       0.0,
       Vec3::Zero()},
      {"touching: cap on the face, off-centre", p, {3, 4, 50}, {3, 4, 10}, 0.0, Vec3::Zero()},
  };
}

TEST(PenetrationKnown, EngineNamesAndFlags) {
  EXPECT_EQ(std::string(kDefaultEngine), "exact");
  const std::vector<std::string> expected = {"exact", "ccd-epa", "ccd-mpr", "reference"};
  EXPECT_EQ(engine_names(), expected);
  EXPECT_EQ(make_engine("no-such-engine"), nullptr);
  EXPECT_EQ(make_engine(""), nullptr);
  for (const std::string& name : engine_names()) {
    const auto engine = make_engine(name);
    ASSERT_NE(engine, nullptr) << name;
    EXPECT_EQ(engine->name(), name);
  }
  const auto exact = make_engine("exact");
  const auto ccd_epa = make_engine("ccd-epa");
  const auto ccd_mpr = make_engine("ccd-mpr");
  const auto reference = make_engine("reference");
  EXPECT_TRUE(exact->exact());
  EXPECT_FALSE(ccd_epa->exact());
  EXPECT_FALSE(ccd_mpr->exact());
  EXPECT_TRUE(reference->exact());
  for (ProbeShape shape : {ProbeShape::prism, ProbeShape::cylinder, ProbeShape::capsule}) {
    EXPECT_TRUE(exact->supports(shape)) << probe_shape_name(shape);
    EXPECT_TRUE(ccd_epa->supports(shape)) << probe_shape_name(shape);
    EXPECT_TRUE(ccd_mpr->supports(shape)) << probe_shape_name(shape);
    EXPECT_EQ(reference->supports(shape), shape == ProbeShape::prism) << probe_shape_name(shape);
  }
  const Part box = make_part(box_corners(10));
  EXPECT_THROW(reference->penetration_depth(ProbePose(cylinder(kR), {-50, 0, 0}, {-7, 0, 0}), box),
               std::invalid_argument);
}

TEST(PenetrationKnown, DecagonalPrismInTheBoxCorners) {
  check_cases(prism_cases(), make_part(box_corners(10)), 1e-9);
}

TEST(PenetrationKnown, DecagonalPrismInTheBoxFaceGrid) {
  // The same box from 6 x 11 x 11 coplanar points: degenerate for GJK and qhull alike.
  const Part part = make_part(box_surface(10, 11));
  EXPECT_EQ(part.hull.vertices().size(), 8u);
  check_cases(prism_cases(), part, 1e-9);
}

TEST(PenetrationKnown, TriangularAnd64SidedPrisms) {
  // Triangle, axis x: vertices at y = r (k = 0) and an edge at y = -r/2 facing
  // -y, so sideways through the box costs 10 + r/2 (the probe moves +y).
  // 64-gon: vertices on ±y and ±z, so 10 + r, in any of four directions.
  const double r = 2.0;
  const ProbeSpec tri = prism(3, r), poly = prism(64, r);
  const std::vector<KnownCase> cases = {
      {"triangle shallow", tri, {-50, 0, 0}, {-7.5, 0, 0}, 2.5, {-1, 0, 0}},
      {"triangle through along x", tri, {-50, 0, 0}, {50, 0, 0}, 10 + r / 2, {0, 1, 0}},
      {"triangle through, off-centre", tri, {-50, 3, 0}, {50, 3, 0}, 7 + r / 2, {0, 1, 0}},
      // Near the -y face: the vertex on +u = +y must clear y = -10.
      {"triangle through, near the -y face", tri, {-50, -9, 0}, {50, -9, 0}, 1 + r, {0, -1, 0}},
      {"triangle touching", tri, {-50, 0, 0}, {-10, 0, 0}, 0.0, Vec3::Zero()},
      {"64-gon shallow", poly, {-50, 0, 0}, {-6, 0, 0}, 4.0, {-1, 0, 0}},
      {"64-gon through along x", poly, {-50, 0, 0}, {50, 0, 0}, 10 + r, Vec3::Zero()},
      {"64-gon through along z, off-centre", poly, {0, -5, -50}, {0, -5, 50}, 5 + r, {0, -1, 0}},
      {"64-gon disjoint", poly, {-50, 0, 0}, {-10.01, 0, 0}, 0.0, Vec3::Zero()},
  };
  check_cases(cases, make_part(box_corners(10)), 1e-9);
}

TEST(PenetrationKnown, CylinderInTheBox) {
  const ProbeSpec c = cylinder(kR);
  const std::vector<KnownCase> cases = {
      {"shallow along +x", c, {-50, 0, 0}, {-7, 0, 0}, 3.0, {-1, 0, 0}},
      {"shallow along -y", c, {0, 50, 0}, {0, 8, 0}, 2.0, {0, 1, 0}},
      {"off-centre: sideways is cheaper", c, {-50, 9, 0}, {-5, 9, 0}, 1.0 + kR, {0, 1, 0}},
      {"through along x", c, {-50, 0, 0}, {50, 0, 0}, 10 + kR, Vec3::Zero()},
      {"through along z, off-centre", c, {2, 6, -50}, {2, 6, 50}, 4 + kR, {0, 1, 0}},
      {"disjoint", c, {-50, 0, 0}, {-10.5, 0, 0}, 0.0, Vec3::Zero()},
      {"disjoint alongside", c, {-50, 0, 12.6}, {50, 0, 12.6}, 0.0, Vec3::Zero()},
      {"touching", c, {-50, 0, 0}, {-10, 0, 0}, 0.0, Vec3::Zero()},
  };
  check_cases(cases, make_part(box_corners(10)), 1e-4);
}

TEST(PenetrationKnown, CapsuleInTheBox) {
  // The capsule is the axis segment grown by r, so its tip reaches r beyond T.
  const ProbeSpec c = capsule(kR);
  const double corner_gap = std::sqrt(3.0);  // tip 1 mm beyond the corner along each axis
  const std::vector<KnownCase> cases = {
      {"cap 3 mm in", c, {-50, 0, 0}, {-7 - kR, 0, 0}, 3.0, {-1, 0, 0}},
      {"tip 3 mm in", c, {-50, 0, 0}, {-7, 0, 0}, 3.0 + kR, {-1, 0, 0}},
      {"segment outside, ball in", c, {-50, 0, 0}, {-11, 0, 0}, kR - 1.0, {-1, 0, 0}},
      {"at the corner",
       c,
       {-50, -50, -50},
       {-11, -11, -11},
       kR - corner_gap,
       Vec3(-1, -1, -1).normalized()},
      {"at the edge, from the side",
       c,
       {-11, -11, -50},
       {-11, -11, 0},
       kR - std::sqrt(2.0),
       Vec3(-1, -1, 0).normalized()},
      {"off-centre: sideways is cheaper", c, {-50, 9, 0}, {-5, 9, 0}, 1.0 + kR, {0, 1, 0}},
      {"through along x", c, {-50, 0, 0}, {50, 0, 0}, 10 + kR, Vec3::Zero()},
      {"disjoint", c, {-50, 0, 0}, {-10.01 - kR, 0, 0}, 0.0, Vec3::Zero()},
      {"touching", c, {-50, 0, 0}, {-10 - kR, 0, 0}, 0.0, Vec3::Zero()},
  };
  check_cases(cases, make_part(box_corners(10)), 1e-6);
}

// The box cases again with box and probe rotated together: the cylinder and
// the capsule are symmetric about their axis, so their answers stay; the
// prism's vertex frame follows the world axes, so only answers that do not
// depend on it (backing out, touching) are checked for it. An oblique axis
// matters: a support direction along the axis then has a radial part of
// rounding noise only.
void check_rotated_box(const Eigen::Matrix3d& rotation) {
  std::vector<Vec3> corners = box_corners(10);
  for (Vec3& p : corners) p = rotation * p;
  const Part part = make_part(corners);
  auto rotated = [&](std::vector<KnownCase> cases) {
    for (KnownCase& c : cases) {
      c.entry = rotation * c.entry;
      c.tip = rotation * c.tip;
      c.normal = rotation * c.normal;
    }
    return cases;
  };
  const ProbeSpec p = prism(10, kR), cyl = cylinder(kR), cap = capsule(kR);
  check_cases(rotated({
                  {"prism shallow", p, {-50, 0, 0}, {-7, 0, 0}, 3.0, {-1, 0, 0}},
                  {"prism touching", p, {-50, 0, 0}, {-10, 0, 0}, 0.0, Vec3::Zero()},
                  {"prism touching, off-centre", p, {-50, 4, -3}, {-10, 4, -3}, 0.0, Vec3::Zero()},
              }),
              part, 1e-9);
  check_cases(
      rotated({
          {"cylinder shallow", cyl, {-50, 0, 0}, {-7, 0, 0}, 3.0, {-1, 0, 0}},
          {"cylinder touching", cyl, {-50, 0, 0}, {-10, 0, 0}, 0.0, Vec3::Zero()},
          {"cylinder touching, off-centre", cyl, {-50, 4, -3}, {-10, 4, -3}, 0.0, Vec3::Zero()},
          {"cylinder off-centre: sideways", cyl, {-50, 9, 0}, {-5, 9, 0}, 1.0 + kR, {0, 1, 0}},
          {"cylinder through", cyl, {-50, 0, 0}, {50, 0, 0}, 10 + kR, Vec3::Zero()},
      }),
      part, 1e-4);
  check_cases(rotated({
                  {"capsule cap 3 mm in", cap, {-50, 0, 0}, {-7 - kR, 0, 0}, 3.0, {-1, 0, 0}},
                  {"capsule touching", cap, {-50, 0, 0}, {-10 - kR, 0, 0}, 0.0, Vec3::Zero()},
                  {"capsule through", cap, {-50, 0, 0}, {50, 0, 0}, 10 + kR, Vec3::Zero()},
              }),
              part, 1e-6);
}

TEST(PenetrationKnown, EveryShapeInARotatedBox) {
  for (int k = 0; k < 24; ++k) {
    SCOPED_TRACE("rotation " + std::to_string(k));
    const Vec3 about =
        Vec3(std::cos(1.3 * k), std::sin(0.7 * k + 1), std::cos(0.4 * k + 2)).normalized();
    check_rotated_box(Eigen::AngleAxisd(0.3 + 0.25 * k, about).toRotationMatrix());
  }
}

TEST(PenetrationKnown, DisjointIsExactlyZero) {
  const Part box = make_part(box_corners(10));
  for (const std::string& name : engine_names()) {
    const auto engine = make_engine(name);
    for (const ProbeSpec& spec : {prism(10, kR), prism(3, 1), cylinder(kR), capsule(kR)}) {
      if (!engine->supports(spec.shape)) continue;
      SCOPED_TRACE(name + " " + probe_shape_name(spec.shape));
      // Far away (culled), and near but clear (past the cheap rejection).
      for (const auto& [entry, tip] : std::vector<std::pair<Vec3, Vec3>>{
               {{-200, 0, 0}, {-150, 0, 0}},
               {{-50, 0, 0}, {-10.6 - kR, 0, 0}},
               {{-50, 0, 10 + kR + 0.2}, {50, 0, 10 + kR + 0.2}},
               {{-50, -50, -50}, {-11.5 - kR, -11.5 - kR, -11.5 - kR}}}) {
        const PenetrationResult r = engine->penetration_depth(ProbePose(spec, entry, tip), box);
        EXPECT_EQ(r.depth, 0.0) << entry.transpose() << " -> " << tip.transpose();
        EXPECT_FALSE(r.intersecting);
      }
    }
  }
}

TEST(PenetrationKnown, ReferenceDepthOfTwoBoxes) {
  // A = [-1, 1]^3 + (s, 0.2, -0.1) against B = [-10, 10]^3: PD = 11 - s
  // along +x (while below 10.8, the cost along +y).
  const std::vector<Vec3> b = box_corners(10);
  for (double s : {1.0, 3.0, 9.5, 10.9}) {
    std::vector<Vec3> a = box_corners(1);
    for (Vec3& p : a) p += Vec3(s, 0.2, -0.1);
    Vec3 normal;
    EXPECT_NEAR(reference_penetration_depth(a, b, &normal), 11 - s, 1e-12) << s;
    EXPECT_LT((normal - Vec3(1, 0, 0)).norm(), 1e-12) << normal.transpose();
  }
  std::vector<Vec3> far = box_corners(1);
  for (Vec3& p : far) p += Vec3(11.5, 0, 0);
  Vec3 normal(1, 1, 1);
  EXPECT_EQ(reference_penetration_depth(far, b, &normal), 0.0);
  EXPECT_EQ(normal, Vec3::Zero());
  // Points inside the polytopes change nothing; the answer is symmetric in A, B.
  std::vector<Vec3> a = box_corners(1);
  for (Vec3& p : a) p += Vec3(0, 0, 9.5);
  std::vector<Vec3> a_filled = a, b_filled = b;
  a_filled.push_back({0, 0, 9.5});
  b_filled.push_back({1, 2, 3});
  b_filled.push_back({10, 0, 0});  // on a face
  EXPECT_NEAR(reference_penetration_depth(a_filled, b_filled), 1.5, 1e-12);
  EXPECT_NEAR(reference_penetration_depth(b, a), 1.5, 1e-12);
}

TEST(PenetrationKnown, SampledSphere) {
  // 3000 points on a 30 mm sphere; a decagonal prism r = 1 mm along a radius,
  // its tip 5 mm inside. Backing out along the axis costs about 5 (a little
  // less: the cap's rim sits where the surface is lower, and the sampled hull
  // lies inside the sphere); any sideways escape costs over 16.
  const Vec3 center(4, -3, 2);
  const Part sphere = make_part(fibonacci_sphere(3000, 30, center));
  const auto exact = make_engine("exact");
  const ProbeSpec spec = prism(10, 1.0);
  for (const Vec3& direction :
       {Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(1, 2, 3).normalized(),
        Vec3(-0.3, 0.9, -0.1).normalized(), Vec3(0.577, -0.577, 0.577).normalized()}) {
    SCOPED_TRACE(direction.transpose());
    const ProbePose pose(spec, center + 80 * direction, center + 25 * direction);
    const PenetrationResult r = exact->penetration_depth(pose, sphere);
    Vec3 normal;
    const double reference =
        reference_penetration_depth(prism_vertices(pose), sphere.hull.vertices(), &normal);
    EXPECT_NEAR(r.depth, reference, 1e-6);
    EXPECT_NEAR(r.depth, 5.0, 0.05);
    EXPECT_NEAR(reference, 5.0, 0.05);
    EXPECT_GT(r.normal.dot(direction), 0.99);
    EXPECT_GT(normal.dot(direction), 0.99);
    // Both normals separate when followed by the depth (and a hair more).
    for (const Vec3& n : {r.normal, normal}) {
      const Vec3 move = (r.depth + 1e-5) * n;
      const ProbePose moved(spec, pose.entry() + move, pose.tip() + move);
      EXPECT_EQ(reference_penetration_depth(prism_vertices(moved), sphere.hull.vertices()), 0.0);
    }
  }
}

TEST(PenetrationKnown, CcdEnginesOnAnAxisAlignedPush) {
  // The simplest case: the baselines are not exact in general, but pushed
  // straight into a box face they find the depth and separate along it.
  const Part box = make_part(box_corners(10));
  const auto exact = make_engine("exact");
  for (const char* name : {"ccd-epa", "ccd-mpr"}) {
    const auto engine = make_engine(name);
    for (const ProbeSpec& spec : {prism(10, kR), cylinder(kR)}) {
      SCOPED_TRACE(std::string(name) + " " + probe_shape_name(spec.shape));
      const ProbePose pose(spec, {-50, 0, 0}, {-7, 0, 0});
      const PenetrationResult r = engine->penetration_depth(pose, box);
      EXPECT_TRUE(r.intersecting);
      EXPECT_NEAR(r.depth, 3.0, 1e-4);
      EXPECT_LT((r.normal - Vec3(-1, 0, 0)).norm(), 1e-4) << r.normal.transpose();
    }
  }
}

}  // namespace
}  // namespace mirsplan

#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/fidelity.h>
#include <mirsplan/random.h>

#include "tests/support/mesh_fixture.h"

namespace mirsplan {
namespace {

using testing_support::box_mesh;

ProbeSpec probe_of(ProbeShape shape, int sides = 10) {
  ProbeSpec spec;
  spec.shape = shape;
  spec.sides = sides;
  spec.radius = 2.5;
  return spec;
}

double body_distance(ProbeShape shape, const Vec3& entry, const Vec3& tip,
                     const SurfaceDistance& organ, double cutoff = 20) {
  return probe_body_distance(ProbePose(probe_of(shape), entry, tip), organ, 0.01, cutoff);
}

// The organ is the box [0, 10]^3; the probe's radius is 2.5.
class BodyDistance : public ::testing::Test {
 protected:
  SurfaceDistance cube{box_mesh(Vec3(0, 0, 0), Vec3(10, 10, 10))};
};

TEST_F(BodyDistance, ClearanceAlongsideIsTheGapBetweenBodyAndFace) {
  // The axis 13 mm up, over the top face: the body's underside 0.5 above it.
  for (ProbeShape shape : {ProbeShape::cylinder, ProbeShape::capsule})
    EXPECT_NEAR(body_distance(shape, Vec3(-20, 5, 13), Vec3(8, 5, 13), cube), 0.5, 0.01);
}

TEST_F(BodyDistance, TipShapeDecidesTheClearanceAhead) {
  // Pointing at the face x = 10 from 4 mm away: a flat tip is 4 mm clear, a
  // capsule's hemisphere 1.5 mm.
  const Vec3 entry(40, 5, 5), tip(14, 5, 5);
  EXPECT_NEAR(body_distance(ProbeShape::cylinder, entry, tip, cube), 4.0, 0.01);
  EXPECT_NEAR(body_distance(ProbeShape::capsule, entry, tip, cube), 1.5, 0.01);
}

TEST_F(BodyDistance, DepthIsThatOfTheProbesDeepestPoint) {
  // Through the middle: the centre, 5 mm deep, is on the axis.
  EXPECT_NEAR(body_distance(ProbeShape::cylinder, Vec3(-20, 5, 5), Vec3(30, 5, 5), cube), -5.0,
              0.01);
  EXPECT_NEAR(body_distance(ProbeShape::prism, Vec3(-20, 5, 5), Vec3(30, 5, 5), cube), -5.0, 0.01);
  // The flat tip 3 mm in reaches 3 mm deep; the capsule's reaches the centre.
  EXPECT_NEAR(body_distance(ProbeShape::cylinder, Vec3(-20, 5, 5), Vec3(3, 5, 5), cube), -3.0,
              0.01);
  EXPECT_NEAR(body_distance(ProbeShape::capsule, Vec3(-20, 5, 5), Vec3(3, 5, 5), cube), -5.0, 0.01);
  // Over an edge: the axis 1 mm above and beside the edge (y = 10, z = 10)
  // along x. The body's deepest point is the one nearest the edge, at
  // 11 - 2.5 / sqrt(2) in y and z, whose nearest faces are y = 10 and z = 10.
  EXPECT_NEAR(body_distance(ProbeShape::cylinder, Vec3(-20, 11, 11), Vec3(30, 11, 11), cube),
              1 - 2.5 / std::sqrt(2.0), 0.01);
}

TEST_F(BodyDistance, FarProbeIsOnlyBoundedByTheCutoff) {
  const double d = body_distance(ProbeShape::cylinder, Vec3(-20, 5, 40), Vec3(30, 5, 40), cube, 5);
  EXPECT_GE(d, 5.0);
  EXPECT_LE(d, 27.5 + 1e-9);  // never above the truth
  // Within the cutoff the answer is exact whatever the cutoff.
  EXPECT_NEAR(body_distance(ProbeShape::cylinder, Vec3(-20, 5, 16), Vec3(30, 5, 16), cube, 5), 3.5,
              0.01);
}

// Against sampling the body: never more than the tolerance above the least
// sample (the answer is within it of the true least), never below it by more
// than the tolerance and the samples' covering radius (the distance is
// 1-Lipschitz): rings 0.5 mm apart, 36 around, every 0.1 mm along the axis.
TEST_F(BodyDistance, AgreesWithSamplingTheBody) {
  Random random(17);
  for (int i = 0; i < 30; ++i) {
    const Vec3 entry(random.uniform(-30, 40), random.uniform(-30, 40), 30);
    const Vec3 tip(random.uniform(-5, 15), random.uniform(-5, 15), random.uniform(-5, 15));
    const ProbePose pose(probe_of(ProbeShape::cylinder), entry, tip);
    const double d = probe_body_distance(pose, cube, 0.01, 100);
    const Vec3 a = pose.axis();
    const Vec3 u = a.cross(Vec3(0.3, 0.5, 0.8)).normalized(), v = a.cross(u);
    double sampled = INFINITY;
    for (double t = 0; t <= pose.length(); t += 0.1)
      for (double rho = 0; rho <= 2.5; rho += 0.5)
        for (int k = 0; k < 36; ++k)
          sampled = std::min(
              sampled, cube(entry + t * a +
                            rho * (std::cos(k * M_PI / 18) * u + std::sin(k * M_PI / 18) * v)));
    EXPECT_LE(d, sampled + 0.01);
    EXPECT_GE(d, sampled - 0.01 - 0.35);
  }
}

// The model's box is [0, 10]^3; the truth is a box 2 mm smaller or larger.
SceneSpec cube_scene() {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) corners.push_back(10 * Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  SceneSpec spec;
  spec.objects.push_back(ObjectSpec{"organ", 2.0, std::nullopt, {{corners}}});
  return spec;
}

FidelityReport measure(const SurfaceDistance& truth, const std::vector<Vec3>& tips) {
  static const Scene scene = Scene::build(cube_scene());
  const auto engine = make_engine(kDefaultEngine);
  const CostFunction cost(scene, probe_of(ProbeShape::cylinder), Vec3(-30, 5, 0), *engine);
  return measure_fidelity(cost, {&truth}, tips, {});
}

TEST(Fidelity, ExactModelAgreesEverywhere) {
  const SurfaceDistance truth(box_mesh(Vec3(0, 0, 0), Vec3(10, 10, 10)));
  std::vector<Vec3> tips;
  for (int i = 0; i <= 20; ++i) tips.push_back(Vec3(-5 + i, 5, 3 + 0.4 * i));
  const FidelityReport r = measure(truth, tips);
  ASSERT_EQ(r.poses.size(), tips.size());
  EXPECT_GT(r.total.pairs, 10);
  EXPECT_EQ(r.total.phantom, 0);
  EXPECT_EQ(r.total.missed, 0);
  EXPECT_EQ(r.total.rate(), 0.0);
  EXPECT_EQ(r.by_object.size(), 1u);
}

TEST(Fidelity, ModelLargerThanTheOrganGivesPhantomContacts) {
  // The probe's axis runs in at z = 11.5 (from z = 0 at the entry): its
  // underside is inside the model box and 1 mm above the true one.
  const SurfaceDistance truth(box_mesh(Vec3(2, 2, 2), Vec3(8, 8, 8)));
  const Vec3 entry(-30, 5, 11.5);
  const auto engine = make_engine(kDefaultEngine);
  static const Scene scene = Scene::build(cube_scene());
  const CostFunction cost(scene, probe_of(ProbeShape::cylinder), entry, *engine);
  const FidelityReport r = measure_fidelity(
      cost, {&truth}, {Vec3(5, 5, 11.5), Vec3(5, 5, 5), Vec3(5, 5, 40)}, {0.0, 0.5, 1.0});
  ASSERT_EQ(r.poses.size(), 3u);
  ASSERT_EQ(r.poses[0].pairs.size(), 1u);
  EXPECT_NEAR(r.poses[0].pairs[0].true_distance, 1.0, 0.05);
  EXPECT_GT(r.poses[0].pairs[0].model_depth, 0.9);
  EXPECT_EQ(r.poses[0].pairs[0].agreement, Agreement::phantom);
  EXPECT_EQ(*r.poses[1].u, 0.5);
  EXPECT_EQ(r.poses[1].pairs[0].agreement, Agreement::contact);
  EXPECT_TRUE(r.poses[2].pairs.empty());  // far from both
  EXPECT_EQ(r.total.pairs, 2);
  EXPECT_EQ(r.total.phantom, 1);
  EXPECT_EQ(r.total.missed, 0);
  EXPECT_DOUBLE_EQ(r.total.rate(), 0.5);
}

TEST(Fidelity, ModelSmallerThanTheOrganMissesContacts) {
  const SurfaceDistance truth(box_mesh(Vec3(-2, -2, -2), Vec3(12, 12, 12)));
  const Vec3 entry(-30, 5, 13.5);
  const auto engine = make_engine(kDefaultEngine);
  static const Scene scene = Scene::build(cube_scene());
  const CostFunction cost(scene, probe_of(ProbeShape::cylinder), entry, *engine);
  // The underside at z = 11: clear of the model, 1 mm inside the truth.
  const FidelityReport r = measure_fidelity(cost, {&truth}, {Vec3(5, 5, 13.5)}, {});
  ASSERT_EQ(r.poses[0].pairs.size(), 1u);
  EXPECT_EQ(r.poses[0].pairs[0].model_depth, 0.0);
  EXPECT_NEAR(r.poses[0].pairs[0].true_distance, -1.0, 0.05);
  EXPECT_EQ(r.poses[0].pairs[0].agreement, Agreement::missed);
  EXPECT_FALSE(r.poses[0].u.has_value());
  EXPECT_EQ(r.by_object[0].missed, 1);
  EXPECT_NEAR(r.by_object[0].max_true_depth, 1.0, 0.05);
}

TEST(Fidelity, ObjectWithoutSourceIsNotMeasured) {
  const Scene scene = Scene::build(cube_scene());
  const auto engine = make_engine(kDefaultEngine);
  const CostFunction cost(scene, probe_of(ProbeShape::cylinder), Vec3(-30, 5, 5), *engine);
  const FidelityReport r = measure_fidelity(cost, {nullptr}, {Vec3(5, 5, 5)}, {});
  EXPECT_TRUE(r.poses[0].pairs.empty());
  EXPECT_EQ(r.total.pairs, 0);
}

}  // namespace
}  // namespace mirsplan

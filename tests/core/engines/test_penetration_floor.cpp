// penetration_depth_above: exact (bit for bit the same as penetration_depth)
// when the depth reaches the floor, and below the floor when it stops early.
#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/penetration.h>
#include <mirsplan/random.h>
#include <mirsplan/scene.h>

namespace mirsplan {
namespace {

Scene ellipsoid_scene() {
  Random random(21);
  PartSpec part;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    part.points.push_back(Vec3(25, 15, 10).cwiseProduct(d.normalized()));
  }
  SceneSpec spec;
  spec.objects.push_back(ObjectSpec{"organ", 1.0, std::nullopt, {part}});
  return Scene::build(spec);
}

TEST(PenetrationFloor, ExactAboveTheFloorAndBelowItWhenStoppedEarly) {
  const Scene scene = ellipsoid_scene();
  const Part& part = scene.objects()[0].parts[0];
  Random random(22);
  int deep = 0;
  for (ProbeShape shape : {ProbeShape::prism, ProbeShape::capsule}) {
    ProbeSpec spec;
    spec.shape = shape;
    const auto engine = make_engine("exact");
    for (int t = 0; t < 80; ++t) {
      const Vec3 entry(random.uniform(-60, 60), random.uniform(-60, 60), 40);
      const Vec3 tip(random.uniform(-20, 20), random.uniform(-12, 12), random.uniform(-8, 8));
      const ProbePose pose(spec, entry, tip);
      const PenetrationResult exact = engine->penetration_depth(pose, part);
      if (exact.depth > 0.0) ++deep;
      for (double floor : {0.0, 0.5 * exact.depth, exact.depth}) {
        const PenetrationResult r = engine->penetration_depth_above(pose, part, floor);
        EXPECT_EQ(r.depth, exact.depth) << "floor " << floor;
        EXPECT_EQ(r.normal, exact.normal);
      }
      for (double floor : {exact.depth + 1e-6, exact.depth + 1.0, exact.depth + 50.0}) {
        const PenetrationResult r = engine->penetration_depth_above(pose, part, floor);
        EXPECT_LT(r.depth, floor);
        EXPECT_GE(r.depth, exact.depth - 1e-9);  // a stop returns an upper bound
      }
    }
  }
  EXPECT_GT(deep, 40);
}

}  // namespace
}  // namespace mirsplan

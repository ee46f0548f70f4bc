// The exact engine's per-thread separation cache changes only how fast a
// disjoint pair is recognised: every result along a trajectory, computed on
// one thread in order (warm), equals bit for bit the result on a fresh thread
// that has never seen the part (cold).
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/penetration.h>
#include <mirsplan/random.h>
#include <mirsplan/synthetic_scene.h>

namespace mirsplan {
namespace {

TEST(PenetrationWarm, ResultsAlongATrajectoryEqualColdOnes) {
  const SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  const Scene scene = Scene::build(abdomen.scene);
  std::vector<const Part*> parts;
  for (const Object& o : scene.objects())
    for (const Part& p : o.parts) parts.push_back(&p);
  Random random(41);
  const PlanRequest& r = abdomen.request;
  for (ProbeShape shape : {ProbeShape::prism, ProbeShape::capsule, ProbeShape::cylinder}) {
    ProbeSpec spec = r.probe;
    spec.shape = shape;
    const auto engine = make_engine("exact");
    // A wandering path from start to goal, in small steps.
    std::vector<Vec3> tips;
    Vec3 bend(random.uniform(-30, 30), random.uniform(-30, 30), random.uniform(-30, 30));
    for (int i = 0; i < 60; ++i) {
      const double u = i / 59.0;
      tips.push_back((1 - u) * r.start + u * r.goal + 4 * u * (1 - u) * bend);
    }
    std::vector<PenetrationResult> warm;
    std::thread([&] {
      for (const Vec3& tip : tips)
        for (const Part* p : parts)
          warm.push_back(engine->penetration_depth(ProbePose(spec, r.entry_point, tip), *p));
    }).join();
    int overlapping = 0, disjoint_checked = 0;
    for (std::size_t t = 0; t < tips.size(); ++t) {
      std::vector<PenetrationResult> cold;
      std::thread([&] {
        for (const Part* p : parts)
          cold.push_back(engine->penetration_depth(ProbePose(spec, r.entry_point, tips[t]), *p));
      }).join();
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const PenetrationResult& w = warm[t * parts.size() + k];
        ASSERT_EQ(w.depth, cold[k].depth) << "tip " << t << " part " << k;
        ASSERT_EQ(w.normal, cold[k].normal) << "tip " << t << " part " << k;
        ASSERT_EQ(w.intersecting, cold[k].intersecting) << "tip " << t << " part " << k;
        if (w.depth > 0)
          ++overlapping;
        else
          ++disjoint_checked;
      }
    }
    EXPECT_GT(overlapping, 20) << probe_shape_name(shape);
    EXPECT_GT(disjoint_checked, 200) << probe_shape_name(shape);
  }
}

}  // namespace
}  // namespace mirsplan

// The objective J and its gradient: G itself by default, the optional terms
// against hand-computed values, and the analytic gradient against finite
// differences where the contact is smooth.
#include <gtest/gtest.h>

#include <mirsplan/bezier.h>
#include <mirsplan/cost.h>
#include <mirsplan/objective.h>
#include <mirsplan/planner.h>
#include <mirsplan/random.h>
#include <mirsplan/synthetic_scene.h>

#include "narrow_phase/clearance.h"
#include "tests/support/point_clouds.h"

namespace mirsplan {
namespace {

using test::box_points;

Scene one_part_scene(std::vector<Vec3> points, double stiffness) {
  SceneSpec spec;
  ObjectSpec o{"organ", stiffness, std::nullopt, {}};
  o.parts.push_back({std::move(points)});
  spec.objects = {o};
  return Scene::build(spec);
}

ProbeSpec capsule(double radius) {
  ProbeSpec p;
  p.shape = ProbeShape::capsule;
  p.radius = radius;
  return p;
}

TEST(Objective, PoseTermsGiveExactlyPoseCostWithoutAMargin) {
  const SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  const Scene scene = Scene::build(abdomen.scene);
  const auto engine = make_engine("exact");
  const CostFunction cost(scene, abdomen.request.probe, abdomen.request.entry_point, *engine);
  Random random(7);
  int touching = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 tip;
    for (int k = 0; k < 3; ++k)
      tip[k] =
          random.uniform(abdomen.request.bounding_box.min[k], abdomen.request.bounding_box.max[k]);
    const PoseTerms terms = cost.pose_terms(tip, 0.0);
    EXPECT_EQ(terms.pd, cost.pose_cost(tip));
    EXPECT_EQ(terms.margin, 0.0);
    touching += terms.pd > 0;
  }
  EXPECT_GT(touching, 50);  // the poses do reach into the organs
}

TEST(Objective, WithoutTermsItIsG) {
  const SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  const Scene scene = Scene::build(abdomen.scene);
  const auto engine = make_engine("exact");
  const PlanRequest& r = abdomen.request;
  const CostFunction cost(scene, r.probe, r.entry_point, *engine);
  const BezierSampler sampler(5, 60);
  const TrajectoryObjective j(cost, sampler, r.start, r.goal, {});
  const std::vector<double> x = {0, 200, 0, 40, 250, 20, -20, 230, 50, 60, 220, 0};
  std::vector<double> gradient(12);
  EXPECT_EQ(j(x.data(), nullptr), j.cost(x.data()));
  EXPECT_EQ(j(x.data(), gradient.data()), j.cost(x.data()));
  EXPECT_GT(j.cost(x.data()), 0.0);
}

// A capsule's shaft through a dense sphere: PD = R + r - (distance of the
// centre to the axis), smooth while the axis passes through the sphere.
TEST(Objective, GradientMatchesFiniteDifferencesThroughASphere) {
  const Scene scene = one_part_scene(test::fibonacci_sphere(4000, 20.0, Vec3::Zero()), 2.0);
  const auto engine = make_engine("exact");
  const Vec3 entry(0, 0, 80), start(0, 0, 60), goal(4, 3, -5);
  const CostFunction cost(scene, capsule(2.0), entry, *engine);
  const BezierSampler sampler(3, 40);
  const TrajectoryObjective j(cost, sampler, start, goal, {});
  const std::vector<double> x = {6, -3, 30, 9, 2, 10};
  std::vector<double> gradient(6);
  const double value = j(x.data(), gradient.data());
  EXPECT_GT(value, 100.0);
  double largest = 0.0;
  for (double g : gradient) largest = std::max(largest, std::abs(g));
  EXPECT_GT(largest, 1.0);
  for (int k = 0; k < 6; ++k) {
    const double h = 1e-4;
    std::vector<double> up = x, down = x;
    up[k] += h, down[k] -= h;
    const double difference = (j.cost(up.data()) - j.cost(down.data())) / (2 * h);
    EXPECT_NEAR(gradient[k], difference, 0.02 * largest) << "coordinate " << k;
  }
}

// A tip poking into a large face, at a slant: the contact is the tip's end,
// s = 1, wherever the face's vertices lie along the shaft.
TEST(Objective, PoseGradientOfATipInsideALargeFace) {
  const Scene scene = one_part_scene(box_points(Vec3(-10, -10, -10), Vec3(10, 10, 10)), 1.0);
  const auto engine = make_engine("exact");
  ProbeSpec prism;
  prism.radius = 1.0;
  const CostFunction cost(scene, prism, Vec3(-30, 0, 50), *engine);
  const Vec3 tip(5, 0, 8);
  const PoseTerms terms = cost.pose_terms(tip, 0.0);
  ASSERT_GT(terms.pd, 0.5);
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-5;
    const double difference =
        (cost.pose_cost(tip + h * Vec3::Unit(k)) - cost.pose_cost(tip - h * Vec3::Unit(k))) /
        (2 * h);
    EXPECT_NEAR(terms.gradient[k], difference, 0.03) << "axis " << k;
  }
  EXPECT_NEAR(terms.gradient.z(), -1.0, 0.03);  // lifting the tip lifts the contact one for one
}

TEST(Objective, SafetyMarginCountsClearanceBelowIt) {
  // Box [-10,10]^3; a vertical capsule of radius 1 at x = 15: clearance 4.
  const Scene scene = one_part_scene(box_points(Vec3(-10, -10, -10), Vec3(10, 10, 10)), 3.0);
  const auto engine = make_engine("exact");
  const CostFunction cost(scene, capsule(1.0), Vec3(15, 0, 50), *engine);
  const Vec3 tip(15, 0, -5);
  const auto c = clearance_below(ProbePose(capsule(1.0), Vec3(15, 0, 50), tip),
                                 scene.objects()[0].parts[0], 10);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->distance, 4.0, 1e-9);
  EXPECT_NEAR(c->direction.x(), 1.0, 1e-9);
  EXPECT_FALSE(clearance_below(ProbePose(capsule(1.0), Vec3(15, 0, 50), tip),
                               scene.objects()[0].parts[0], 4.0));
  const PoseTerms wide = cost.pose_terms(tip, 6.0);
  EXPECT_EQ(wide.pd, 0.0);
  EXPECT_NEAR(wide.margin, 3.0 * (6.0 - 4.0), 1e-9);
  EXPECT_LT(wide.gradient.x(), 0.0);  // moving away in +x lowers the term
  EXPECT_NEAR(wide.gradient.y(), 0.0, 1e-12);
  EXPECT_EQ(cost.pose_terms(tip, 3.0).margin, 0.0);  // farther than the margin
  // Penetrated: PD plus the whole margin, e * (PD + m).
  const PoseTerms inside = cost.pose_terms(Vec3(15, 0, -5) + Vec3(-8, 0, 0), 6.0);
  EXPECT_GT(inside.pd, 0.0);
  EXPECT_NEAR(inside.margin, 3.0 * 6.0, 1e-12);
}

TEST(Objective, LengthTermIsTheWeightTimesThePathLength) {
  // No organ near the path: J = w * length exactly, and its gradient is smooth.
  const Scene scene = one_part_scene(box_points(Vec3(500, 500, 500), Vec3(510, 510, 510)), 1.0);
  const auto engine = make_engine("exact");
  const CostFunction cost(scene, ProbeSpec{}, Vec3(0, 0, 100), *engine);
  const BezierSampler sampler(4, 50);
  ObjectiveTerms terms;
  terms.length_weight = 0.25;
  const TrajectoryObjective j(cost, sampler, Vec3(0, 0, 90), Vec3(30, 0, 0), terms);
  const std::vector<double> x = {10, 20, 60, -5, 10, 30, 25, -10, 10};
  std::vector<double> gradient(9);
  const double value = j(x.data(), gradient.data());
  EXPECT_EQ(j.cost(x.data()), 0.0);
  EXPECT_NEAR(value, 0.25 * j.path_length(x.data()), 1e-12);
  EXPECT_GT(j.path_length(x.data()), (Vec3(30, 0, 0) - Vec3(0, 0, 90)).norm());
  for (int k = 0; k < 9; ++k) {
    const double h = 1e-6;
    std::vector<double> up = x, down = x;
    up[k] += h, down[k] -= h;
    EXPECT_NEAR(gradient[k], (j(up.data(), nullptr) - j(down.data(), nullptr)) / (2 * h), 1e-6)
        << k;
  }
}

TEST(Objective, PlanWithTermsReportsGAndTheMinimisedObjective) {
  const SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  const Scene scene = Scene::build(abdomen.scene);
  PlanRequest r = abdomen.request;
  r.steps = 30;
  r.optimizer.max_evaluations = 400;
  const PlanResult plain = plan(scene, r);
  EXPECT_EQ(plain.objective, plain.cost);
  r.terms.length_weight = 5.0;
  const PlanResult shorter = plan(scene, r);
  EXPECT_LE(shorter.objective, shorter.initial_objective);
  double sum = 0;
  for (const auto& s : shorter.trace) sum += s.pd;
  EXPECT_NEAR(shorter.cost, sum, 1e-9 * (1 + sum));  // cost is G, not J
  EXPECT_NEAR(shorter.objective, shorter.cost + 5.0 * shorter.path_length,
              1e-6 * shorter.objective);
  EXPECT_LT(shorter.path_length, plain.path_length);  // the weight shortens the path
}

}  // namespace
}  // namespace mirsplan

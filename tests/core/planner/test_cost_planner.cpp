#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/planner.h>
#include <mirsplan/synthetic_scene.h>

#include "tests/support/point_clouds.h"
#include "tests/support/synthetic_plans.h"
#include "tests/support/test_paths.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

using test::box_points;

// "soft": two parts, [-10,10]^3 and [-10,10]^2 x [-10,5]; "stiff": [90,110]x[-10,10]^2.
Scene two_object_scene(std::optional<double> soft_limit = std::nullopt) {
  SceneSpec spec;
  ObjectSpec soft{"soft", 2.0, soft_limit, {}};
  soft.parts.push_back({box_points(Vec3(-10, -10, -10), Vec3(10, 10, 10))});
  soft.parts.push_back({box_points(Vec3(-10, -10, -10), Vec3(10, 10, 5))});
  ObjectSpec stiff{"stiff", 5.0, 0.0, {}};
  stiff.parts.push_back({box_points(Vec3(90, -10, -10), Vec3(110, 10, 10))});
  spec.objects = {soft, stiff};
  return Scene::build(spec);
}

ProbeSpec thin_prism() {
  ProbeSpec p;
  p.radius = 1.0;
  return p;
}

TEST(Cost, ObjectDepthIsItsDeepestPart) {
  const Scene scene = two_object_scene();
  const auto engine = make_engine("exact");
  // Probe straight down the z axis: the tip 3 mm into the top face z = 10.
  const CostFunction cost(scene, thin_prism(), Vec3(0, 0, 60), *engine);
  double by_object[2];
  EXPECT_NEAR(cost.pose_cost(Vec3(0, 0, 7), by_object), 2.0 * 3.0, 1e-9);
  EXPECT_NEAR(by_object[0], 3.0, 1e-9);
  EXPECT_EQ(by_object[1], 0.0);
  // Tip at z = 2: 8 mm into the first part, 3 mm into the second: the object's PD is 8.
  EXPECT_NEAR(cost.pose_cost(Vec3(0, 0, 2), by_object), 2.0 * 8.0, 1e-9);
  EXPECT_NEAR(by_object[0], 8.0, 1e-9);
}

TEST(Cost, PoseCostWeighsEachObjectByItsStiffness) {
  const Scene scene = two_object_scene();
  const auto engine = make_engine("exact");
  // A probe along x from the far side, through the stiff box into the soft one.
  const CostFunction cost(scene, thin_prism(), Vec3(200, 0, 0), *engine);
  double by_object[2];
  const double g = cost.pose_cost(Vec3(6, 0, 0), by_object);
  EXPECT_NEAR(by_object[0], 4.0, 1e-9);  // tip 4 mm past x = 10
  EXPECT_GT(by_object[1], 10.0);         // the stiff box is skewered: sideways escape
  EXPECT_NEAR(g, 2.0 * by_object[0] + 5.0 * by_object[1], 1e-12);
}

TEST(Cost, TrajectoryCostIsTheSumOverSamples) {
  const Scene scene = two_object_scene();
  const auto engine = make_engine("exact");
  const CostFunction cost(scene, thin_prism(), Vec3(0, 0, 60), *engine);
  const std::vector<Vec3> tips = {Vec3(0, 0, 30), Vec3(0, 0, 9), Vec3(0, 0, 7)};
  EXPECT_NEAR(cost.trajectory_cost(tips), 2.0 * (0.0 + 1.0 + 3.0), 1e-9);
}

TEST(Feasibility, FlagsDepthsOverTheObjectsLimit) {
  for (double tip_z : {9.0, 7.0}) {
    const Scene scene = two_object_scene(2.0);  // soft may take 2 mm
    EvaluateRequest r;
    r.entry_point = Vec3(0, 0, 60);
    r.probe = thin_prism();
    r.use_tips = true;
    r.tips = {Vec3(0, 0, 20), Vec3(0, 0, tip_z)};
    const EvaluateResult e = evaluate(scene, r);
    EXPECT_EQ(e.feasible, tip_z == 9.0) << "tip z " << tip_z;  // 1 mm ok, 3 mm not
    EXPECT_NEAR(e.max_penetration_by_object[0], 10.0 - tip_z, 1e-9);
    ASSERT_EQ(e.trace.size(), 2u);
    EXPECT_FALSE(e.trace[0].u.has_value());
    EXPECT_NEAR(e.cost_per_step, e.cost / 2, 1e-15);
  }
}

TEST(Feasibility, AnyContactWithAZeroLimitObjectIsInfeasible) {
  const Scene scene = two_object_scene();
  EvaluateRequest r;
  r.entry_point = Vec3(100, 0, 60);
  r.probe = thin_prism();
  r.use_tips = true;
  r.tips = {Vec3(100, 0, 9.9)};  // 0.1 mm into "stiff", max_penetration 0
  const EvaluateResult e = evaluate(scene, r);
  EXPECT_FALSE(e.feasible);
  EXPECT_NEAR(e.max_penetration_by_object[1], 0.1, 1e-9);
  r.tips = {Vec3(100, 0, 10.5)};
  EXPECT_TRUE(evaluate(scene, r).feasible);
}

// A quadratic curve down the z axis from (0, 0, 30) to 3 mm into "soft"'s
// top, at 11 steps.
EvaluateRequest down_the_axis() {
  EvaluateRequest r;
  r.entry_point = Vec3(0, 0, 60);
  r.probe = thin_prism();
  r.control_points = {Vec3(0, 0, 30), Vec3(0, 0, 20), Vec3(0, 0, 7)};
  r.steps = 11;
  return r;
}

TEST(Evaluate, ControlPointsAreSampledAtSteps) {
  const Scene scene = two_object_scene();
  const EvaluateRequest r = down_the_axis();
  const EvaluateResult e = evaluate(scene, r);
  ASSERT_EQ(e.trace.size(), 11u);
  EXPECT_EQ(*e.trace[0].u, 0.0);
  EXPECT_EQ(*e.trace[10].u, 1.0);
  EXPECT_EQ(e.trace[10].tip, Vec3(0, 0, 7));
  EXPECT_NEAR(e.trace[10].pd, 6.0, 1e-9);
  double sum = 0;
  for (const auto& s : e.trace) sum += s.pd;
  EXPECT_NEAR(e.cost, sum, 1e-12);
}

TEST(Evaluate, WithoutTraceGivesTheSameTotalsAndNoSamples) {
  const Scene scene = two_object_scene(2.0);
  EvaluateRequest r = down_the_axis();
  const EvaluateResult full = evaluate(scene, r);
  r.trace = false;
  const EvaluateResult totals = evaluate(scene, r);
  EXPECT_TRUE(totals.trace.empty());
  EXPECT_EQ(totals.cost, full.cost);  // bit for bit: the same sum in the same order
  EXPECT_EQ(totals.cost_per_step, full.cost_per_step);
  EXPECT_EQ(totals.max_penetration_by_object, full.max_penetration_by_object);
  EXPECT_NEAR(totals.max_penetration_by_object[0], 3.0, 1e-9);  // the tip ends 3 mm into "soft"
  EXPECT_FALSE(totals.feasible);
  EXPECT_EQ(totals.feasible, full.feasible);
}

// Every planner contract, for each optimiser.
class SyntheticPlan : public test::SyntheticAbdomenPlans {};

TEST_P(SyntheticPlan, ResultIsConsistentAndBetterThanTheStart) {
  const PlanRequest r = request(400);
  const PlanResult p = plan(*scene_, r);
  EXPECT_EQ(p.status, PlanStatus::succeeded);
  ASSERT_EQ(p.control_points.size(), 6u);
  EXPECT_EQ(p.control_points.front(), r.start);
  EXPECT_EQ(p.control_points.back(), r.goal);
  EXPECT_LT(p.cost, p.initial_cost);
  EXPECT_LE(p.evaluations, 400);
  // Nelder–Mead uses the whole budget here; multistart stops once its descents settle.
  if (r.optimizer.method == "nelder-mead") {
    EXPECT_EQ(p.evaluations, 400);
  }
  EXPECT_DOUBLE_EQ(p.cost_per_step, p.cost / 30);
  ASSERT_EQ(p.trace.size(), 30u);
  double sum = 0;
  for (const auto& s : p.trace) sum += s.pd;
  EXPECT_NEAR(sum, p.cost, 1e-9 * (1 + p.cost));
  // The result's cost is what evaluate() says of its control points.
  EvaluateRequest e;
  e.entry_point = r.entry_point;
  e.probe = r.probe;
  e.control_points = p.control_points;
  e.steps = r.steps;
  EXPECT_EQ(evaluate(*scene_, e).cost, p.cost);
  EXPECT_EQ(p.feasible, is_feasible(*scene_, p.max_penetration_by_object));
  ASSERT_FALSE(p.convergence.empty());
  EXPECT_LE(p.convergence.size(), kMaxConvergencePoints);
  EXPECT_EQ(p.convergence.front().cost, p.initial_cost);
  EXPECT_EQ(p.convergence.back().cost, p.cost);
}

TEST_P(SyntheticPlan, EveryControlPointStaysInTheBox) {
  for (std::uint64_t seed : {1, 2, 3}) {
    PlanRequest r = request(300);
    r.optimizer.seed = seed;
    // A tight box around start and goal makes the bound bite.
    r.bounding_box = Box::empty();
    r.bounding_box.extend(r.start), r.bounding_box.extend(r.goal);
    r.bounding_box = r.bounding_box.grown(5.0);
    const PlanResult p = plan(*scene_, r);
    for (const Vec3& c : p.control_points) EXPECT_TRUE(r.bounding_box.contains(c)) << c.transpose();
  }
}

TEST_P(SyntheticPlan, SameSeedSameResultBitForBit) {
  const PlanResult a = plan(*scene_, request(250));
  const PlanResult b = plan(*scene_, request(250));
  EXPECT_EQ(a.control_points, b.control_points);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.initial_cost, b.initial_cost);
  PlanRequest other = request(250);
  other.optimizer.seed = 2;
  EXPECT_NE(plan(*scene_, other).initial_cost, a.initial_cost);
}

TEST_P(SyntheticPlan, StraightInitialTrajectoryStartsOnTheSegment) {
  PlanRequest r = request(1);
  r.optimizer.initial = InitialTrajectory::straight;
  const PlanResult p = plan(*scene_, r);
  for (int i = 0; i <= r.degree; ++i) {
    const Vec3 expected = r.start + (double(i) / r.degree) * (r.goal - r.start);
    EXPECT_LT((p.control_points[i] - expected).norm(), 1e-12);
  }
  EXPECT_EQ(p.cost, p.initial_cost);
}

TEST_P(SyntheticPlan, DegreeOneHasNothingToOptimise) {
  PlanRequest r = request(100);
  r.degree = 1;
  const PlanResult p = plan(*scene_, r);
  EXPECT_EQ(p.evaluations, 1);
  EXPECT_EQ(p.cost, p.initial_cost);
  EXPECT_EQ(p.control_points.size(), 2u);
}

TEST_P(SyntheticPlan, CancellationReturnsBestSoFarMarkedCancelled) {
  CancellationToken cancel;
  long seen = 0;
  RunControl callbacks;
  callbacks.cancel = &cancel;
  callbacks.progress = [&](const Progress& p) {
    seen = p.evaluations;
    if (p.evaluations == 25) cancel.cancel();
  };
  const PlanResult p = plan(*scene_, request(100000), callbacks);
  EXPECT_EQ(p.status, PlanStatus::cancelled);
  EXPECT_EQ(p.evaluations, 25);
  EXPECT_EQ(seen, 25);
  EXPECT_LE(p.cost, p.initial_cost);
  EXPECT_EQ(p.trace.size(), 30u);
}

TEST_P(SyntheticPlan, UnknownEngineOrMethodIsRejected) {
  PlanRequest r = request(10);
  r.engine = "fast";
  EXPECT_THROW(plan(*scene_, r), std::invalid_argument);
  r = request(10);
  r.optimizer.method = "simplex";
  EXPECT_THROW(plan(*scene_, r), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Methods, SyntheticPlan, ::testing::Values("multistart", "nelder-mead"));

TEST(SyntheticPlanThreads, MultistartGivesTheSameResultOnAnyThreadCount) {
  const SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  const Scene scene = Scene::build(abdomen.scene);
  PlanRequest r = abdomen.request;
  r.steps = 30;
  r.optimizer.method = "multistart";
  r.optimizer.max_evaluations = 600;
  const PlanResult serial = plan(scene, r);
  const test::ThreadRunner threads(3);
  RunControl callbacks;
  callbacks.runner = &threads;
  long last = 0;
  bool monotone = true;
  callbacks.progress = [&](const Progress& p) {
    monotone = monotone && p.evaluations >= last;
    last = p.evaluations;
  };
  const PlanResult parallel = plan(scene, r, callbacks);
  EXPECT_EQ(parallel.control_points, serial.control_points);
  EXPECT_EQ(parallel.cost, serial.cost);
  EXPECT_EQ(parallel.evaluations, serial.evaluations);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, parallel.evaluations);
}

// The real abdomen (HuBMAP VH male) from ../shared, both of its requests.
class RealAbdomen : public ::testing::TestWithParam<const char*> {};

TEST_P(RealAbdomen, PlanCurvesAwayFromTheStraightLineAndLowersTheCost) {
  const std::string dir = test::hubmap_dir();
  const api::json scene_doc = api::parse_json_text(test::read_file(dir + "/scene.json"));
  const Scene scene = api::build_scene(api::parse_scene(scene_doc), &scene_doc);
  ASSERT_EQ(scene.objects().size(), 11u);
  ASSERT_EQ(scene.part_count(), 59u);
  const api::json request_doc =
      api::parse_json_text(test::read_file(dir + "/requests/" + GetParam() + ".json"));
  PlanRequest r = api::parse_plan_request(request_doc, scene);
  r.steps = 40;
  r.optimizer.max_evaluations = 600;
  // The straight line crosses the bowel (the data set's README): a positive cost.
  EvaluateRequest straight;
  straight.entry_point = r.entry_point;
  straight.probe = r.probe;
  straight.control_points = {r.start, r.goal};
  straight.steps = r.steps;
  const EvaluateResult line = evaluate(scene, straight);
  EXPECT_GT(line.cost, 0.0);
  const PlanResult p = plan(scene, r);
  EXPECT_LT(p.cost, p.initial_cost);
  for (const Vec3& c : p.control_points) EXPECT_TRUE(r.bounding_box.contains(c));
  EXPECT_EQ(p.trace.size(), 40u);
}

INSTANTIATE_TEST_SUITE_P(Requests, RealAbdomen,
                         ::testing::Values("cholecystectomy", "kidney-approach"));

}  // namespace
}  // namespace mirsplan

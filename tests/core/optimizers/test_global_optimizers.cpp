// The optimiser contracts for the alternatives to the default (NLopt's global
// methods and the CMA-ES), on functions with known minima and on the example.
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/planner.h>

#include "tests/support/box_problems.h"
#include "tests/support/optimizer_contracts.h"
#include "tests/support/test_paths.h"

namespace mirsplan {
namespace {

using test::box_problem;
using test::expect_inside;
using test::Points;

// How close each method gets on the two known answers: the shifted quadratic
// in 6-D (20,000 evaluations: largest coordinate error, cost) and the corner
// minimum in 2-D (5,000 evaluations: coordinate error). The evolutionary
// methods without a local search (ISRES, ESCH) converge slowly.
struct Accuracy {
  double quadratic_x, quadratic_cost, corner_x;
};
const std::map<std::string, Accuracy> kAccuracy = {
    {"cmaes", {1e-6, 1e-10, 1e-12}},         {"nlopt:mlsl", {1e-8, 1e-14, 1e-12}},
    {"nlopt:crs2-lm", {1e-6, 1e-10, 1e-12}}, {"nlopt:isres", {2e-2, 2e-3, 2e-3}},
    {"nlopt:esch", {5e-2, 5e-3, 5e-2}},
};

// The method is the test's parameter.
OptimizerOptions options(long evaluations, double tolerance = 1e-9) {
  return test::optimizer_options("", evaluations, tolerance);
}

class GlobalOptimizer : public ::testing::TestWithParam<const char*> {
 protected:
  OptimizerResult minimize(const OptimizationProblem& p, const OptimizerOptions& o,
                           const RunControl& c = {}) const {
    OptimizerOptions with_method = o;
    with_method.method = GetParam();
    return make_optimizer(GetParam())->minimize(p, with_method, c);
  }
  const Accuracy& accuracy() const { return kAccuracy.at(GetParam()); }
};

TEST_P(GlobalOptimizer, IsChosenByNameAndListed) {
  const auto optimizer = make_optimizer(GetParam());
  ASSERT_NE(optimizer, nullptr);
  EXPECT_STREQ(optimizer->name(), GetParam());
  const auto& names = optimizer_names();
  EXPECT_NE(std::find(names.begin(), names.end(), GetParam()), names.end());
}

TEST_P(GlobalOptimizer, FindsTheMinimumOfAShiftedQuadratic) {
  auto tried = std::make_shared<Points>();
  const auto p =
      box_problem(6, test::shifted_quadratic, -10, 10, std::vector<double>(6, 5.0), tried);
  const auto r = minimize(p, options(20000));
  ASSERT_EQ(r.x.size(), 6u);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.x[j], 0.5 * j, accuracy().quadratic_x) << j;
  EXPECT_LT(r.cost, accuracy().quadratic_cost);
  EXPECT_EQ(r.initial_cost, test::shifted_quadratic(p.x0.data(), nullptr));
  EXPECT_EQ(tried->front(), p.x0);  // x0 is evaluated first
  EXPECT_LE(r.evaluations, 20000);
  expect_inside(*tried, -10, 10);
}

TEST_P(GlobalOptimizer, FindsTheMinimumOnTheBoundaryAndNeverLeavesTheBox) {
  auto tried = std::make_shared<Points>();
  const auto p = box_problem(2, test::outside_minimum, -1, 1, {0, 0}, tried);
  const auto r = minimize(p, options(5000));
  EXPECT_NEAR(r.x[0], 1.0, accuracy().corner_x);
  EXPECT_NEAR(r.x[1], -1.0, accuracy().corner_x);
  EXPECT_GE(r.cost, 13.0);
  expect_inside(*tried, -1, 1);
}

TEST_P(GlobalOptimizer, NeverReturnsACostAboveTheStart) {
  // From the minimum itself: nothing can be better, so the answer is x0.
  const std::vector<double> minimum = {0, 0.5, 1, 1.5, 2, 2.5};
  const auto at_minimum =
      minimize(box_problem(6, test::shifted_quadratic, -10, 10, minimum), options(500));
  EXPECT_EQ(at_minimum.initial_cost, 0.0);
  EXPECT_EQ(at_minimum.cost, 0.0);
  EXPECT_EQ(at_minimum.x, minimum);
  // From a point outside the box: the start is its projection.
  auto tried = std::make_shared<Points>();
  const auto p = box_problem(
      3, [](const double* x, double* g) { return test::egg_crate(3, x, g); }, -2, 2, {9, -9, 0.5},
      tried);
  const auto r = minimize(p, options(300));
  EXPECT_EQ(tried->front(), (std::vector<double>{2, -2, 0.5}));
  EXPECT_EQ(r.initial_cost, test::egg_crate(3, tried->front().data(), nullptr));
  EXPECT_LE(r.cost, r.initial_cost);
  expect_inside(*tried, -2, 2);
}

TEST_P(GlobalOptimizer, HonoursTheEvaluationBudget) {
  for (long budget : {1L, 2L, 7L, 50L, 333L}) {
    auto tried = std::make_shared<Points>();
    const auto r = minimize(test::kinked_problem(tried), options(budget));
    test::expect_within_budget(r, budget);
    if (budget <= 50) {
      EXPECT_EQ(r.evaluations, budget) << budget;  // too few to converge
    }
    EXPECT_EQ(static_cast<long>(tried->size()), r.evaluations) << budget;
    EXPECT_EQ(r.initial_cost, 2 + 1 + 4 + std::sin(2.0));
  }
}

TEST_P(GlobalOptimizer, CancellationStopsItWithTheBestSoFar) {
  test::expect_cancellation_honoured([this](const OptimizationProblem& p, const RunControl& c) {
    return minimize(p, options(100000), c);
  });
}

TEST_P(GlobalOptimizer, TimeLimitStopsTheSearch) {
  auto o = options(100000000, 1e-300);
  o.time_limit_ms = 50;
  test::expect_timed_out(minimize(test::slow_problem(), o), 100000000);
}

TEST_P(GlobalOptimizer, SameSeedSameResultBitForBit) {
  auto first = std::make_shared<Points>(), second = std::make_shared<Points>();
  const auto a = minimize(test::egg_crate_problem(first), options(3000, 1e-6));
  const auto b = minimize(test::egg_crate_problem(second), options(3000, 1e-6));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(*first, *second);  // the same trial points in the same order
  EXPECT_LT(a.cost, a.initial_cost);
}

TEST_P(GlobalOptimizer, NothingToOptimiseInZeroDimensions) {
  const auto r = minimize(test::zero_dimensional_problem(), options(100));
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.cost, 4.5);
}

// One plan on the shipped example, cut to 30 steps and 300 evaluations.
TEST_P(GlobalOptimizer, PlansTheShippedExample) {
  const std::string examples = test::source_dir() + "/clients/examples/";
  const api::json scene_doc =
      api::parse_json_text(test::read_file(examples + "synthetic-abdomen.scene.json"));
  const Scene scene = api::build_scene(api::parse_scene(scene_doc), &scene_doc);
  PlanRequest r = api::parse_plan_request(
      api::parse_json_text(test::read_file(examples + "synthetic-abdomen.request.json")), scene);
  r.steps = 30;
  r.optimizer.method = GetParam();
  r.optimizer.max_evaluations = 300;
  const PlanResult p = plan(scene, r);
  EXPECT_TRUE(std::isfinite(p.cost));
  EXPECT_LE(p.cost, p.initial_cost);
  EXPECT_GT(p.initial_cost, 0.0);  // a random curve through the organs
  EXPECT_LE(p.evaluations, 300);
  ASSERT_EQ(p.control_points.size(), static_cast<std::size_t>(r.degree) + 1);
  for (const Vec3& c : p.control_points) EXPECT_TRUE(r.bounding_box.contains(c)) << c.transpose();
}

INSTANTIATE_TEST_SUITE_P(Methods, GlobalOptimizer,
                         ::testing::Values("cmaes", "nlopt:mlsl", "nlopt:crs2-lm", "nlopt:isres",
                                           "nlopt:esch"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == ':' || c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace mirsplan

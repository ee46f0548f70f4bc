// The default optimiser on functions with known minima and gradients.
#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/optimizer.h>

#include "optimizers/multistart.h"
#include "optimizers/projected_gradient.h"
#include "tests/support/box_problems.h"
#include "tests/support/optimizer_contracts.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

using test::box_problem;
using test::shifted_quadratic;

OptimizerOptions options(long evaluations, double tolerance = 1e-9) {
  return test::optimizer_options("multistart", evaluations, tolerance);
}

OptimizerResult minimize(const OptimizationProblem& p, const OptimizerOptions& o,
                         const RunControl& c = {}) {
  return make_optimizer("multistart")->minimize(p, o, c);
}

// A double well tilted to the left: local minimum near x = +0.96, global near x = -1.03.
double tilted_well(const double* x, double* g) {
  const double v = x[0] * x[0] - 1.0;
  if (g) g[0] = 4.0 * x[0] * v + 0.3;
  return v * v + 0.3 * x[0];
}

TEST(Multistart, IsTheDefaultAndChosenByName) {
  EXPECT_STREQ(kDefaultMethod, "multistart");
  EXPECT_EQ(OptimizerOptions{}.method, "multistart");
  ASSERT_NE(make_optimizer("multistart"), nullptr);
  EXPECT_STREQ(make_optimizer("multistart")->name(), "multistart");
}

TEST(Multistart, FindsTheMinimumOfAShiftedQuadratic) {
  const auto p = box_problem(6, shifted_quadratic, -10, 10, std::vector<double>(6, 5.0));
  const auto r = minimize(p, options(20000));
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.x[j], 0.5 * j, 1e-4);
  EXPECT_LT(r.cost, 1e-7);
  EXPECT_EQ(r.initial_cost, shifted_quadratic(p.x0.data(), nullptr));
  EXPECT_LT(r.evaluations, 20000);  // it stopped by itself
}

TEST(Multistart, StopsAtTheBoundAndNeverLeavesTheBox) {
  // Unconstrained minimum at (3, -4); the box [-1, 1]^2 puts it at (1, -1).
  auto tried = std::make_shared<test::Points>();
  const auto p = box_problem(2, test::outside_minimum, -1, 1, {0, 0}, tried);
  const auto r = minimize(p, options(5000));
  EXPECT_NEAR(r.x[0], 1.0, 1e-9);
  EXPECT_NEAR(r.x[1], -1.0, 1e-9);
  test::expect_inside(*tried, -1, 1);
}

TEST(Multistart, FindsTheDeeperBasinThatADescentFromX0Misses) {
  const auto p = box_problem(1, tilted_well, -2, 2, {1.2});
  OptimizerOptions o = options(2000);
  const RunControl none;
  EvaluationTracker single(p, o, none);
  projected_gradient_descent(p, single, p.x0, o.tolerance);
  EXPECT_GT(single.best_x()[0], 0.0);  // the local minimum on the right
  const auto r = minimize(p, o);
  EXPECT_LT(r.x[0], -1.0);
  EXPECT_NEAR(r.x[0], -1.0356, 1e-3);  // root of 4x(x^2-1) + 0.3 = 0 on the left
  EXPECT_LT(r.cost, single.best_cost());
}

TEST(Multistart, HonoursTheEvaluationBudgetAndNeverWorsensTheStart) {
  for (long budget : {1L, 5L, 9L, 13L, 57L}) {
    auto tried = std::make_shared<test::Points>();
    const auto r = minimize(test::kinked_problem(tried), options(budget));
    test::expect_within_budget(r, budget);
    EXPECT_EQ(static_cast<long>(tried->size()), r.evaluations) << budget;
    EXPECT_EQ(r.initial_cost, 2 + 1 + 4 + std::sin(2.0));
    for (std::size_t i = 1; i < r.convergence.size(); ++i) {
      EXPECT_LT(r.convergence[i].cost, r.convergence[i - 1].cost);
      EXPECT_GT(r.convergence[i].evaluation, r.convergence[i - 1].evaluation);
    }
  }
}

TEST(Multistart, SameResultBitForBitOnAnyThreadCount) {
  const auto p = test::egg_crate_problem();
  const auto serial = minimize(p, options(3000));
  for (int threads : {2, 3}) {
    const test::ThreadRunner runner(threads);
    RunControl control;
    control.runner = &runner;
    const auto parallel = minimize(p, options(3000), control);
    EXPECT_EQ(parallel.x, serial.x) << threads;
    EXPECT_EQ(parallel.cost, serial.cost) << threads;
    EXPECT_EQ(parallel.evaluations, serial.evaluations) << threads;
    EXPECT_EQ(parallel.restarts, serial.restarts) << threads;
  }
  // A different seed draws other random starts.
  OptimizerOptions other = options(3000);
  other.seed = 2;
  const auto moved = minimize(p, other);
  EXPECT_EQ(moved.initial_cost, serial.initial_cost);  // x0 is the problem's
}

TEST(Multistart, CancellationReturnsTheBestSoFar) {
  test::expect_cancellation_honoured([](const OptimizationProblem& p, const RunControl& c) {
    return minimize(p, options(100000), c);
  });
}

TEST(Multistart, TimeLimitStopsTheSearch) {
  auto o = options(100000000, 1e-300);
  o.restarts = 1000;
  o.time_limit_ms = 50;
  test::expect_timed_out(minimize(test::slow_problem(), o), 100000000);
}

TEST(Multistart, ProgressComesFromOneThreadAtATimeAndOnlyGrows) {
  const auto p = box_problem(6, shifted_quadratic, -10, 10, std::vector<double>(6, 5.0));
  const test::ThreadRunner runner(3);
  std::atomic<int> inside{0};
  bool overlapped = false, shrank = false;
  long last = 0;
  double best = INFINITY;
  RunControl control;
  control.runner = &runner;
  control.progress = [&](const Progress& pr) {
    if (inside++ > 0) overlapped = true;
    if (pr.evaluations < last || pr.best_cost > best) shrank = true;
    last = pr.evaluations;
    best = pr.best_cost;
    --inside;
  };
  const auto r = minimize(p, options(2000), control);
  EXPECT_FALSE(overlapped);
  EXPECT_FALSE(shrank);
  EXPECT_EQ(last, r.evaluations);
  EXPECT_EQ(best, r.cost);
}

TEST(Multistart, NothingToOptimiseInZeroDimensions) {
  const auto r = minimize(test::zero_dimensional_problem(), options(100));
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.cost, 4.5);
}

}  // namespace
}  // namespace mirsplan

namespace mirsplan {
namespace {

// The egg crate in six dimensions: per coordinate deepest near x_j = +-1.0,
// shallower basins further out.
double egg_crate(const double* x, double* g) { return test::egg_crate(6, x, g); }

TEST(Multistart, MoreBudgetOrMoreRestartsOnlyContinueTheSearch) {
  const auto p = box_problem(6, egg_crate, -6, 6, {5, 5, -5, -5, 4, -4});
  bool spent_more = false;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    // Unbounded, the search stops by itself after 330-450 evaluations here.
    OptimizerOptions small = options(360, 1e-6);
    small.seed = seed;
    OptimizerOptions large = small;
    large.max_evaluations = 4 * small.max_evaluations;
    OptimizerOptions patient = small, more_patient = small;
    patient.max_evaluations = more_patient.max_evaluations = 1000000;
    more_patient.restarts = 4 * patient.restarts;
    const auto a = minimize(p, small), b = minimize(p, large);
    EXPECT_LE(b.cost, a.cost) << seed;
    EXPECT_LE(minimize(p, more_patient).cost, minimize(p, patient).cost) << seed;
    spent_more = spent_more || b.evaluations > a.evaluations;
  }
  EXPECT_TRUE(spent_more);  // the small budget ran out and the larger one was used
}

TEST(Multistart, ExploresOnTheCoarseStandInButReportsOnlyTheObjective) {
  auto p = box_problem(6, egg_crate, -6, 6, {5, 5, -5, -5, 4, -4});
  std::atomic<long> coarse_calls{0};
  // The stand-in has the same basins, 1000 higher: its values must never
  // become the result's cost or its history.
  p.coarse_objective_with_gradient = [&](const double* x, double* g) {
    ++coarse_calls;
    return egg_crate(x, g) + 1000.0;
  };
  const auto r = minimize(p, options(3000, 1e-6));
  EXPECT_GT(coarse_calls.load(), 0);
  EXPECT_EQ(r.cost, egg_crate(r.x.data(), nullptr));
  for (const ConvergencePoint& c : r.convergence) EXPECT_LT(c.cost, 100.0);
  EXPECT_LE(r.evaluations, 3000);
  // 6 coordinates, each in its deepest well (x ~ +-1.0): 6 (cos(3) + 0.1) ~ -5.34.
  EXPECT_LT(r.cost, -5.3);
}

TEST(Multistart, WarmStartSettlesX0WithoutExploring) {
  const auto p = box_problem(6, egg_crate, -6, 6, {1.0, 1.0, -1.0, -1.0, 1.0, -1.0});
  OptimizerOptions warm = options(3000, 1e-6);
  warm.warm_start = true;
  const auto w = minimize(p, warm);
  const auto cold = minimize(p, options(3000, 1e-6));
  EXPECT_LE(w.cost, w.initial_cost);
  EXPECT_LT(w.evaluations, cold.evaluations);
  EXPECT_NEAR(w.cost, cold.cost, 1e-6);  // x0 already sits in the deepest basin
}

}  // namespace
}  // namespace mirsplan

// The default optimiser on functions with known minima and gradients.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/multistart.h"
#include "core/optimizer.h"
#include "core/projected_gradient.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

using Gradient = std::function<double(const double*, double*)>;

OptimizationProblem problem(int n, Gradient f, double lo, double hi, std::vector<double> x0) {
  OptimizationProblem p;
  p.dimension = n;
  p.objective_with_gradient = f;
  p.objective = [f, n](const double* x) {
    std::vector<double> unused(n);
    return f(x, unused.data());
  };
  p.lower.assign(n, lo);
  p.upper.assign(n, hi);
  p.x0 = std::move(x0);
  return p;
}

OptimizerOptions options(long evaluations, double tolerance = 1e-9) {
  OptimizerOptions o;
  o.method = "multistart";
  o.max_evaluations = evaluations;
  o.tolerance = tolerance;
  return o;
}

OptimizerResult minimize(const OptimizationProblem& p, const OptimizerOptions& o,
                         const OptimizerControl& c = {}) {
  return make_optimizer("multistart")->minimize(p, o, c);
}

// sum_j (j+1) (x_j - j/2)^2, minimum 0 at x_j = j/2.
double shifted_quadratic(const double* x, double* g) {
  double s = 0;
  for (int j = 0; j < 6; ++j) {
    s += (j + 1) * (x[j] - 0.5 * j) * (x[j] - 0.5 * j);
    if (g) g[j] = 2.0 * (j + 1) * (x[j] - 0.5 * j);
  }
  return s;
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
  const auto p = problem(6, shifted_quadratic, -10, 10, std::vector<double>(6, 5.0));
  const auto r = minimize(p, options(20000));
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.x[j], 0.5 * j, 1e-4);
  EXPECT_LT(r.cost, 1e-7);
  EXPECT_EQ(r.initial_cost, shifted_quadratic(p.x0.data(), nullptr));
  EXPECT_LT(r.evaluations, 20000);  // it stopped by itself
}

TEST(Multistart, StopsAtTheBoundAndNeverLeavesTheBox) {
  // Unconstrained minimum at (3, -4); the box [-1, 1]^2 puts it at (1, -1).
  std::vector<std::vector<double>> tried;
  const auto p = problem(2, [&](const double* x, double* g) {
    tried.push_back({x[0], x[1]});
    if (g) g[0] = 2 * (x[0] - 3), g[1] = 2 * (x[1] + 4);
    return std::pow(x[0] - 3, 2) + std::pow(x[1] + 4, 2);
  }, -1, 1, {0, 0});
  const auto r = minimize(p, options(5000));
  EXPECT_NEAR(r.x[0], 1.0, 1e-9);
  EXPECT_NEAR(r.x[1], -1.0, 1e-9);
  ASSERT_FALSE(tried.empty());
  for (const auto& x : tried)
    for (double v : x) {
      EXPECT_GE(v, -1.0);
      EXPECT_LE(v, 1.0);
    }
}

TEST(Multistart, FindsTheDeeperBasinThatADescentFromX0Misses) {
  const auto p = problem(1, tilted_well, -2, 2, {1.2});
  OptimizerOptions o = options(2000);
  const OptimizerControl none;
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
    std::atomic<long> calls{0};
    const auto p = problem(4, [&](const double* x, double* g) {
      ++calls;
      if (g) g[0] = x[0] > 0 ? 1 : -1, g[1] = x[1] > 1 ? 1 : -1, g[2] = 2 * x[2], g[3] = std::cos(x[3]);
      return std::abs(x[0]) + std::abs(x[1] - 1) + x[2] * x[2] + std::sin(x[3]);
    }, -3, 3, {2, 2, 2, 2});
    const auto r = minimize(p, options(budget));
    EXPECT_LE(r.evaluations, budget) << budget;
    EXPECT_EQ(calls.load(), r.evaluations) << budget;
    EXPECT_EQ(r.initial_cost, 2 + 1 + 4 + std::sin(2.0));
    EXPECT_LE(r.cost, r.initial_cost);
    ASSERT_FALSE(r.convergence.empty());
    EXPECT_EQ(r.convergence.front().evaluation, 1);
    EXPECT_EQ(r.convergence.back().cost, r.cost);
    for (std::size_t i = 1; i < r.convergence.size(); ++i) {
      EXPECT_LT(r.convergence[i].cost, r.convergence[i - 1].cost);
      EXPECT_GT(r.convergence[i].evaluation, r.convergence[i - 1].evaluation);
    }
  }
}

TEST(Multistart, SameResultBitForBitOnAnyThreadCount) {
  const auto p = problem(6, [](const double* x, double* g) {
    double s = 0;
    for (int j = 0; j < 6; ++j) {
      s += std::cos(3 * x[j]) + 0.1 * x[j] * x[j];
      if (g) g[j] = -3 * std::sin(3 * x[j]) + 0.2 * x[j];
    }
    return s;
  }, -4, 4, {1, 2, 3, -1, -2, -3});
  const auto serial = minimize(p, options(3000));
  for (int threads : {2, 3}) {
    const test::ThreadRunner runner(threads);
    OptimizerControl control;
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
  CancellationToken cancel;
  std::atomic<long> calls{0};
  const auto p = problem(2, [&](const double* x, double* g) {
    if (++calls == 40) cancel.cancel();
    if (g) g[0] = 2 * x[0] + std::cos(x[0]) * 3, g[1] = 2 * x[1];
    return x[0] * x[0] + x[1] * x[1] + 3 * std::sin(x[0]);
  }, -10, 10, {7, 7});
  OptimizerControl control;
  control.cancel = &cancel;
  const auto r = minimize(p, options(100000), control);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.evaluations, 40);  // checked before every evaluation
  EXPECT_LT(r.cost, r.initial_cost);
  EXPECT_EQ(p.objective(r.x.data()), r.cost);
}

TEST(Multistart, TimeLimitStopsTheSearch) {
  const auto p = problem(2, [](const double* x, double* g) {
    volatile double s = 0;
    for (int i = 0; i < 200000; ++i) s = s + 1e-9;  // ~0.2 ms a call
    if (g) g[0] = std::cos(x[0]), g[1] = std::cos(x[1]);
    return std::sin(x[0]) + std::sin(x[1]) + s;
  }, -100, 100, {7, 7});
  auto o = options(100000000, 1e-300);
  o.restarts = 1000;
  o.time_limit_ms = 50;
  const auto r = minimize(p, o);
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(r.evaluations, 100000000);
  EXPECT_LE(r.cost, r.initial_cost);
}

TEST(Multistart, ProgressComesFromOneThreadAtATimeAndOnlyGrows) {
  const auto p = problem(6, shifted_quadratic, -10, 10, std::vector<double>(6, 5.0));
  const test::ThreadRunner runner(3);
  std::atomic<int> inside{0};
  bool overlapped = false, shrank = false;
  long last = 0;
  double best = INFINITY;
  OptimizerControl control;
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
  const auto p = problem(0, [](const double*, double*) { return 4.5; }, 0, 0, {});
  const auto r = minimize(p, options(100));
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.cost, 4.5);
}

}  // namespace
}  // namespace mirsplan

namespace mirsplan {
namespace {

// Many basins in six dimensions: sum_j cos(3 x_j) + 0.1 x_j^2, per
// coordinate deepest near x_j = +-1.0, shallower ones further out.
double egg_crate(const double* x, double* g) {
  double s = 0;
  for (int j = 0; j < 6; ++j) {
    s += std::cos(3 * x[j]) + 0.1 * x[j] * x[j];
    if (g) g[j] = -3 * std::sin(3 * x[j]) + 0.2 * x[j];
  }
  return s;
}

TEST(Multistart, MoreBudgetOrMoreRestartsOnlyContinueTheSearch) {
  const auto p = problem(6, egg_crate, -6, 6, {5, 5, -5, -5, 4, -4});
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
  auto p = problem(6, egg_crate, -6, 6, {5, 5, -5, -5, 4, -4});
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
  const auto p = problem(6, egg_crate, -6, 6, {1.0, 1.0, -1.0, -1.0, 1.0, -1.0});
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

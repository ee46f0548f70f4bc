#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/optimizer.h>

#include "tests/support/optimizer_contracts.h"

namespace mirsplan {
namespace {

OptimizationProblem problem(int n, std::function<double(const double*)> f, double lo, double hi,
                            std::vector<double> x0) {
  OptimizationProblem p;
  p.dimension = n;
  p.objective = std::move(f);
  p.lower.assign(n, lo);
  p.upper.assign(n, hi);
  p.x0 = std::move(x0);
  return p;
}

OptimizerOptions options(long evaluations, double tolerance = 1e-8) {
  OptimizerOptions o = test::optimizer_options("", evaluations, tolerance);
  o.restarts = 5;
  return o;
}

OptimizerResult minimize(const OptimizationProblem& p, const OptimizerOptions& o,
                         const RunControl& c = {}) {
  return make_optimizer("nelder-mead")->minimize(p, o, c);
}

TEST(NelderMead, FindsTheMinimumOfAShiftedQuadratic) {
  const auto p = problem(
      6,
      [](const double* x) {
        double s = 0;
        for (int j = 0; j < 6; ++j) s += (j + 1) * (x[j] - 0.5 * j) * (x[j] - 0.5 * j);
        return s;
      },
      -10, 10, std::vector<double>(6, 5.0));
  const auto r = minimize(p, options(20000));
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.x[j], 0.5 * j, 1e-5);
  EXPECT_LT(r.cost, 1e-9);
  EXPECT_GT(r.initial_cost, r.cost);
}

TEST(NelderMead, FindsTheRosenbrockValley) {
  const auto p = problem(
      2,
      [](const double* x) { return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2); },
      -5, 5, {-1.2, 1.0});
  const auto r = minimize(p, options(20000, 1e-10));
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 1e-4);
  EXPECT_NEAR(r.initial_cost, 24.2, 1e-12);  // f(-1.2, 1) = 24.2
}

TEST(NelderMead, StopsAtTheBoundWhenTheMinimumLiesOutside) {
  // Unconstrained minimum at (3, -4); the box [-1, 1]^2 puts it at (1, -1).
  test::Points tried;
  const auto p = problem(2,
                         [&](const double* x) {
                           tried.push_back({x[0], x[1]});
                           return std::pow(x[0] - 3, 2) + std::pow(x[1] + 4, 2);
                         },
                         -1, 1, {0, 0});
  const auto r = minimize(p, options(5000));
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], -1.0, 1e-6);
  test::expect_inside(tried, -1, 1);
}

TEST(NelderMead, HonoursTheEvaluationBudgetAndNeverWorsensTheStart) {
  long calls = 0;
  const auto p =
      problem(4,
              [&](const double* x) {
                ++calls;
                return std::abs(x[0]) + std::abs(x[1] - 1) + x[2] * x[2] + std::sin(x[3]);
              },
              -3, 3, {2, 2, 2, 2});
  const auto r = minimize(p, options(57));
  test::expect_within_budget(r, 57);
  EXPECT_EQ(r.evaluations, 57);
  EXPECT_EQ(calls, 57);
  ASSERT_FALSE(r.convergence.empty());
  EXPECT_EQ(r.convergence.front().cost, r.initial_cost);
  for (std::size_t i = 1; i < r.convergence.size(); ++i)
    EXPECT_LT(r.convergence[i].cost, r.convergence[i - 1].cost);
}

TEST(NelderMead, RestartsAfterConvergenceUntilNoImprovement) {
  const auto p = problem(3, [](const double* x) { return x[0] * x[0] + x[1] * x[1] + x[2] * x[2]; },
                         -1, 1, {0.9, -0.9, 0.5});
  auto o = options(100000, 1e-6);
  const auto r = minimize(p, o);
  EXPECT_GE(r.restarts, 1);
  EXPECT_LE(r.restarts, o.restarts);
  EXPECT_LT(r.evaluations, 100000);  // it stopped by itself
  EXPECT_LT(r.cost, 1e-10);
}

TEST(NelderMead, SameInputSameResultBitForBit) {
  const auto p = problem(6,
                         [](const double* x) {
                           double s = 0;
                           for (int j = 0; j < 6; ++j) s += std::cos(3 * x[j]) + 0.1 * x[j] * x[j];
                           return s;
                         },
                         -4, 4, {1, 2, 3, -1, -2, -3});
  const auto a = minimize(p, options(3000));
  const auto b = minimize(p, options(3000));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(NelderMead, CancellationReturnsTheBestSoFar) {
  CancellationToken cancel;
  long calls = 0;
  const auto p = problem(2,
                         [&](const double* x) {
                           if (++calls == 40) cancel.cancel();
                           return x[0] * x[0] + x[1] * x[1];
                         },
                         -10, 10, {7, 7});
  RunControl control;
  control.cancel = &cancel;
  test::expect_cancelled_at(p, minimize(p, options(100000), control), 40);
}

TEST(NelderMead, TimeLimitStopsTheSearch) {
  const auto p = problem(2,
                         [](const double* x) {
                           const double s = test::slow_down();
                           return x[0] * x[0] + x[1] * x[1] + s;
                         },
                         -10, 10, {7, 7});
  auto o = options(100000000, 1e-300);
  o.time_limit_ms = 50;
  test::expect_timed_out(minimize(p, o), 100000000);
}

TEST(NelderMead, ReportsProgressAfterEveryEvaluation) {
  std::vector<Progress> seen;
  const auto p = problem(2, [](const double* x) { return std::abs(x[0]) + std::abs(x[1]); }, -1, 1,
                         {0.5, 0.5});
  RunControl control;
  control.progress = [&](const Progress& pr) { seen.push_back(pr); };
  const auto r = minimize(p, options(30), control);
  ASSERT_EQ(seen.size(), 30u);
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(seen[i].evaluations, static_cast<long>(i + 1));
  EXPECT_EQ(seen.back().best_cost, r.cost);
}

TEST(NelderMead, IsChosenByName) {
  ASSERT_NE(make_optimizer("nelder-mead"), nullptr);
  EXPECT_STREQ(make_optimizer("nelder-mead")->name(), "nelder-mead");
  EXPECT_EQ(make_optimizer("simplex"), nullptr);
}

}  // namespace
}  // namespace mirsplan

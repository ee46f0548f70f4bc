// IPOP-CMA-ES beyond the common contracts (test_global_optimizers.cpp):
// Rosenbrock's valley, the restart schedule, the seed.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "optimizers/cmaes.h"
#include "tests/support/box_problems.h"

namespace mirsplan {
namespace {

using test::box_problem;

OptimizerOptions options(long evaluations, double tolerance = 1e-10) {
  return test::optimizer_options("cmaes", evaluations, tolerance);
}

TEST(Cmaes, FindsTheRosenbrockValley) {
  for (int n : {2, 6}) {
    const auto p = box_problem(
        n, [n](const double* x, double* g) { return test::rosenbrock(n, x, g); }, -5, 5,
        std::vector<double>(n, -1.2));
    const auto r = Cmaes().minimize(p, options(20000), {});
    for (int j = 0; j < n; ++j) EXPECT_NEAR(r.x[j], 1.0, 1e-6) << n << " " << j;
    EXPECT_LT(r.cost, 1e-12) << n;
  }
}

// On a constant function nothing ever ranks: each run stops by TolFun after
// 10 + ceil(30 n / lambda) generations, and the next has twice the population.
// In 2-D, lambda = 4 + floor(3 ln 2) = 6: runs of 6 x 20, 12 x 15, 24 x 13 and
// 48 x 12 evaluations, so after x0 and 1,000 evaluations the fourth run is going.
TEST(Cmaes, RestartsWithADoubledPopulationUntilTheBudgetEnds) {
  auto tried = std::make_shared<std::vector<std::vector<double>>>();
  const auto p = box_problem(
      2, [](const double*, double*) { return 1.0; }, -1, 1, {0.25, 0.5}, tried);
  const auto r = Cmaes().minimize(p, options(1000), {});
  EXPECT_EQ(r.restarts, 3);
  EXPECT_EQ(r.evaluations, 1000);
  EXPECT_EQ(r.x, p.x0);  // nothing beat it
  const auto two = Cmaes().minimize(p, options(1 + 120 + 180 + 1), {});
  EXPECT_EQ(two.restarts, 2);  // the third run's first sample
  const auto one = Cmaes().minimize(p, options(1 + 120 + 180), {});
  EXPECT_EQ(one.restarts, 1);
}

TEST(Cmaes, TheSeedChoosesTheSamples) {
  auto a = std::make_shared<std::vector<std::vector<double>>>();
  auto b = std::make_shared<std::vector<std::vector<double>>>();
  auto egg = [](const double* x, double* g) { return test::egg_crate(4, x, g); };
  OptimizerOptions other = options(200);
  other.seed = 2;
  Cmaes().minimize(box_problem(4, egg, -4, 4, {1, 2, 3, -1}, a), options(200), {});
  Cmaes().minimize(box_problem(4, egg, -4, 4, {1, 2, 3, -1}, b), other, {});
  ASSERT_EQ(a->size(), 200u);
  ASSERT_EQ(b->size(), 200u);
  EXPECT_EQ(a->front(), b->front());  // both start at x0
  EXPECT_NE((*a)[1], (*b)[1]);
}

// sigma0 is 0.3 of each side: the same seed on a box 100 times longer along
// x samples the same unit-cube points, 100 times further out along x.
TEST(Cmaes, FirstStepIsAFractionOfEachSide) {
  auto first_generation = [](double side_x) {
    auto tried = std::make_shared<std::vector<std::vector<double>>>();
    OptimizationProblem p = box_problem(
        2, [](const double* x, double*) { return x[0] + x[1]; }, 0, 10, {side_x / 2, 5}, tried);
    p.upper[0] = side_x;
    Cmaes().minimize(p, options(1 + 6), {});  // x0 and the first generation (lambda 6)
    return *tried;
  };
  const auto wide = first_generation(1000), square = first_generation(10);
  ASSERT_EQ(wide.size(), 7u);
  ASSERT_EQ(square.size(), 7u);
  double unit_squares = 0;
  for (std::size_t i = 1; i < wide.size(); ++i) {
    EXPECT_NEAR(wide[i][0] - 500, 100 * (square[i][0] - 5), 1e-9);
    EXPECT_EQ(wide[i][1], square[i][1]);
    unit_squares += std::pow((square[i][0] - 5) / 10, 2) + std::pow((square[i][1] - 5) / 10, 2);
  }
  // The spread in the unit cube: sigma0 = 0.3 (root mean square of 12 normal deviates, scaled).
  const double rms = std::sqrt(unit_squares / 12);
  EXPECT_GT(rms, 0.5 * Cmaes::kInitialStep);
  EXPECT_LT(rms, 1.5 * Cmaes::kInitialStep);
}

}  // namespace
}  // namespace mirsplan

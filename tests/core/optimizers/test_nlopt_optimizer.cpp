// NLopt's methods beyond the common contracts (test_global_optimizers.cpp):
// names, MLSL's gradient, the seed, and runs from several threads at once.
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "optimizers/nlopt_optimizer.h"
#include "tests/support/box_problems.h"

namespace mirsplan {
namespace {

using test::box_problem;

OptimizerOptions options(const char* method, long evaluations) {
  return test::optimizer_options(method, evaluations, 1e-6);
}

TEST(NloptOptimizer, KnowsOnlyItsOwnNames) {
  for (const char* name : {"nlopt:mlsl", "nlopt:crs2-lm", "nlopt:isres", "nlopt:esch"}) {
    const auto optimizer = NloptOptimizer::make(name);
    ASSERT_NE(optimizer, nullptr) << name;
    EXPECT_STREQ(optimizer->name(), name);
  }
  EXPECT_EQ(NloptOptimizer::make("nlopt:direct"), nullptr);
  EXPECT_EQ(NloptOptimizer::make("mlsl"), nullptr);
  EXPECT_EQ(make_optimizer("nlopt:"), nullptr);
}

TEST(NloptOptimizer, MlslSearchesLocallyWithTheGradient) {
  long with_gradient = 0;
  OptimizationProblem p =
      box_problem(6, test::shifted_quadratic, -10, 10, std::vector<double>(6, 5.0));
  const auto f = p.objective_with_gradient;
  p.objective_with_gradient = [&](const double* x, double* g) {
    ++with_gradient;
    return f(x, g);
  };
  const auto r = make_optimizer("nlopt:mlsl")->minimize(p, options("nlopt:mlsl", 2000), {});
  EXPECT_GT(with_gradient, 0);
  EXPECT_LT(with_gradient, r.evaluations);  // the sampling phase needs no gradient
  EXPECT_LT(r.cost, 1e-12);
  p.objective_with_gradient = nullptr;
  EXPECT_THROW(make_optimizer("nlopt:mlsl")->minimize(p, options("nlopt:mlsl", 2000), {}),
               std::invalid_argument);
}

TEST(NloptOptimizer, TheSeedChoosesTheRandomSamples) {
  auto egg = [](const double* x, double* g) { return test::egg_crate(4, x, g); };
  for (const char* method : {"nlopt:crs2-lm", "nlopt:isres", "nlopt:esch"}) {
    auto a = std::make_shared<std::vector<std::vector<double>>>();
    auto b = std::make_shared<std::vector<std::vector<double>>>();
    OptimizerOptions other = options(method, 300);
    other.seed = 2;
    make_optimizer(method)->minimize(box_problem(4, egg, -4, 4, {1, 2, 3, -1}, a),
                                     options(method, 300), {});
    make_optimizer(method)->minimize(box_problem(4, egg, -4, 4, {1, 2, 3, -1}, b), other, {});
    EXPECT_EQ(a->front(), b->front()) << method;  // x0
    EXPECT_NE(*a, *b) << method;
  }
}

// NLopt's random stream is shared: runs on several threads at once take
// turns, so each gives what it gives alone.
TEST(NloptOptimizer, RunsOnSeveralThreadsGiveTheSerialResults) {
  auto egg = [](const double* x, double* g) { return test::egg_crate(6, x, g); };
  const std::vector<double> x0 = {1, 2, 3, -1, -2, -3};
  const char* methods[] = {"nlopt:crs2-lm", "nlopt:isres", "nlopt:esch", "nlopt:mlsl"};
  std::vector<OptimizerResult> serial, parallel(4);
  for (const char* m : methods)
    serial.push_back(
        make_optimizer(m)->minimize(box_problem(6, egg, -4, 4, x0), options(m, 2000), {}));
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      parallel[i] = make_optimizer(methods[i])
                        ->minimize(box_problem(6, egg, -4, 4, x0), options(methods[i], 2000), {});
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(parallel[i].x, serial[i].x) << methods[i];
    EXPECT_EQ(parallel[i].cost, serial[i].cost) << methods[i];
    EXPECT_EQ(parallel[i].evaluations, serial[i].evaluations) << methods[i];
  }
}

}  // namespace
}  // namespace mirsplan

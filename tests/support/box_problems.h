// Box-bounded test functions with known minima, and the problems the
// optimiser tests share: the problem records every point it is asked to
// evaluate.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mirsplan/cancellation.h>
#include <mirsplan/optimizer.h>

namespace mirsplan::test {

using Gradient = std::function<double(const double*, double*)>;
using Points = std::vector<std::vector<double>>;

// A budget and a tolerance for `method` (empty: the caller sets it).
inline OptimizerOptions optimizer_options(const std::string& method, long evaluations,
                                          double tolerance) {
  OptimizerOptions o;
  o.method = method;
  o.max_evaluations = evaluations;
  o.tolerance = tolerance;
  return o;
}

// f and its gradient on [lo, hi]^n from x0; every evaluated point lands in *tried.
inline OptimizationProblem box_problem(
    int n, Gradient f, double lo, double hi, std::vector<double> x0,
    std::shared_ptr<std::vector<std::vector<double>>> tried = nullptr) {
  OptimizationProblem p;
  p.dimension = n;
  p.objective_with_gradient = [f, n, tried](const double* x, double* g) {
    if (tried) tried->emplace_back(x, x + n);
    return f(x, g);
  };
  p.objective = [f, n, tried](const double* x) {
    if (tried) tried->emplace_back(x, x + n);
    std::vector<double> unused(n);
    return f(x, unused.data());
  };
  p.lower.assign(n, lo);
  p.upper.assign(n, hi);
  p.x0 = std::move(x0);
  return p;
}

// sum_j (j+1) (x_j - j/2)^2 over 6 coordinates: minimum 0 at x_j = j/2.
inline double shifted_quadratic(const double* x, double* g) {
  double s = 0;
  for (int j = 0; j < 6; ++j) {
    s += (j + 1) * (x[j] - 0.5 * j) * (x[j] - 0.5 * j);
    if (g) g[j] = 2.0 * (j + 1) * (x[j] - 0.5 * j);
  }
  return s;
}

// (x0 - 3)^2 + (x1 + 4)^2: in [-1, 1]^2 its minimum is the corner (1, -1), value 13.
inline double outside_minimum(const double* x, double* g) {
  if (g) g[0] = 2 * (x[0] - 3), g[1] = 2 * (x[1] + 4);
  return std::pow(x[0] - 3, 2) + std::pow(x[1] + 4, 2);
}

// Rosenbrock's valley in n dimensions: minimum 0 at (1, ..., 1).
inline double rosenbrock(int n, const double* x, double* g) {
  double s = 0;
  if (g) std::fill(g, g + n, 0.0);
  for (int j = 0; j + 1 < n; ++j) {
    const double a = x[j + 1] - x[j] * x[j], b = 1 - x[j];
    s += 100 * a * a + b * b;
    if (g) g[j] += -400 * x[j] * a - 2 * b, g[j + 1] += 200 * a;
  }
  return s;
}

// Many basins: sum_j cos(3 x_j) + 0.1 x_j^2, for the determinism checks.
inline double egg_crate(int n, const double* x, double* g) {
  double s = 0;
  for (int j = 0; j < n; ++j) {
    s += std::cos(3 * x[j]) + 0.1 * x[j] * x[j];
    if (g) g[j] = -3 * std::sin(3 * x[j]) + 0.2 * x[j];
  }
  return s;
}

// |x0| + |x1 - 1| + x2^2 + sin x3 on [-3, 3]^4 from (2, 2, 2, 2), where it is
// 2 + 1 + 4 + sin 2: kinks and a slope, on which small budgets run out.
inline OptimizationProblem kinked_problem(std::shared_ptr<Points> tried = nullptr) {
  return box_problem(
      4,
      [](const double* x, double* g) {
        if (g)
          g[0] = x[0] > 0 ? 1 : -1, g[1] = x[1] > 1 ? 1 : -1, g[2] = 2 * x[2],
          g[3] = std::cos(x[3]);
        return std::abs(x[0]) + std::abs(x[1] - 1) + x[2] * x[2] + std::sin(x[3]);
      },
      -3, 3, {2, 2, 2, 2}, std::move(tried));
}

// x0^2 + x1^2 + 3 sin x0 on [-10, 10]^2 from (7, 7); its n-th evaluation
// cancels `token`, and `calls` counts the evaluations.
inline OptimizationProblem cancelling_problem(long n, CancellationToken& token,
                                              std::atomic<long>& calls) {
  return box_problem(2,
                     [n, &token, &calls](const double* x, double* g) {
                       if (++calls == n) token.cancel();
                       if (g) g[0] = 2 * x[0] + 3 * std::cos(x[0]), g[1] = 2 * x[1];
                       return x[0] * x[0] + x[1] * x[1] + 3 * std::sin(x[0]);
                     },
                     -10, 10, {7, 7});
}

// Spins about 0.2 ms and returns 2e-4 for an objective to add, so that
// time_limit_ms has something to cut.
inline double slow_down() {
  volatile double s = 0;
  for (int i = 0; i < 200000; ++i) s = s + 1e-9;
  return s;
}

// sin x0 + sin x1 on [-100, 100]^2 from (7, 7), about 0.2 ms an evaluation.
inline OptimizationProblem slow_problem() {
  return box_problem(2,
                     [](const double* x, double* g) {
                       const double s = slow_down();
                       if (g) g[0] = std::cos(x[0]), g[1] = std::cos(x[1]);
                       return std::sin(x[0]) + std::sin(x[1]) + s;
                     },
                     -100, 100, {7, 7});
}

// The egg crate in 6-D on [-4, 4]^6 from (1, 2, 3, -1, -2, -3), for the
// determinism checks.
inline OptimizationProblem egg_crate_problem(std::shared_ptr<Points> tried = nullptr) {
  return box_problem(
      6, [](const double* x, double* g) { return egg_crate(6, x, g); }, -4, 4,
      {1, 2, 3, -1, -2, -3}, std::move(tried));
}

// A constant 4.5 in zero dimensions: nothing to optimise.
inline OptimizationProblem zero_dimensional_problem() {
  return box_problem(0, [](const double*, double*) { return 4.5; }, 0, 0, {});
}

}  // namespace mirsplan::test

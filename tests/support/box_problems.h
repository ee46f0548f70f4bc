// Box-bounded test functions with known minima, for the optimiser tests: the
// problem records every point it is asked to evaluate.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "core/optimizer.h"

namespace mirsplan::test {

using Gradient = std::function<double(const double*, double*)>;

// f and its gradient on [lo, hi]^n from x0; every evaluated point lands in *tried.
inline OptimizationProblem box_problem(int n, Gradient f, double lo, double hi, std::vector<double> x0,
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

}  // namespace mirsplan::test

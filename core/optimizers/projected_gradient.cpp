#include "optimizers/projected_gradient.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace mirsplan {
namespace {

constexpr double kArmijo = 1e-4;
constexpr std::size_t kMemory = 8;    // non-monotone window (iterations)
constexpr double kFirstStep = 0.05;   // first move: this fraction of the box's largest side
constexpr double kLongestStep = 0.5;  // no step longer than half of it
// Stalled: the last kMemory iterations lowered f by less than this fraction.
constexpr double kStall = 1e-3;

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void projected_gradient_descent(const OptimizationProblem& p, EvaluationTracker& f,
                                std::vector<double> x, double tolerance) {
  const int n = p.dimension;
  if (n == 0) return;
  p.clamp_into_box(x);
  double extent = 0.0;
  for (int j = 0; j < n; ++j) extent = std::max(extent, p.upper[j] - p.lower[j]);
  std::vector<double> g(n), trial(n), trial_g(n), d(n);
  double fx = f(x.data(), g.data());
  double gmax = max_abs(g);
  if (!std::isfinite(fx) || gmax == 0.0) return;  // a flat start gives no direction
  double alpha = kFirstStep * extent / gmax;
  std::deque<double> recent{fx};
  while (!f.should_stop()) {
    // d = P(x - alpha g) - x, P the projection (clamp) onto the box.
    for (int j = 0; j < n; ++j) d[j] = x[j] - alpha * g[j];
    p.clamp_into_box(d);
    for (int j = 0; j < n; ++j) d[j] -= x[j];
    const double dmax = max_abs(d);
    if (dmax < tolerance) break;     // projected-gradient stationarity, to the tolerance
    const double slope = dot(g, d);  // < 0 for a descent direction
    if (slope >= 0.0) break;
    const double reference = *std::max_element(recent.begin(), recent.end());
    double lambda = 1.0, ft = 0.0;
    bool accepted = false;
    while (!f.should_stop() && lambda * dmax >= tolerance) {
      // Clamped again: x + λd is inside the box in exact arithmetic, not always in rounding.
      for (int j = 0; j < n; ++j) trial[j] = x[j] + lambda * d[j];
      p.clamp_into_box(trial);
      ft = f(trial.data(), trial_g.data());
      if (ft <= reference + kArmijo * lambda * slope) {
        accepted = true;
        break;
      }
      // Minimiser of the quadratic through f(x), the slope and f(trial), safeguarded.
      const double curvature = ft - fx - lambda * slope;
      double next = curvature > 0.0 ? -0.5 * lambda * lambda * slope / curvature : 0.5 * lambda;
      lambda = std::clamp(next, 0.1 * lambda, 0.5 * lambda);
    }
    if (!accepted) break;
    // Barzilai–Borwein: alpha = s.s / s.y, bounded so a step stays within the box's scale.
    double ss = 0.0, sy = 0.0;
    for (int j = 0; j < n; ++j) {
      const double s = trial[j] - x[j], y = trial_g[j] - g[j];
      ss += s * s;
      sy += s * y;
    }
    x.swap(trial);
    g.swap(trial_g);
    fx = ft;
    recent.push_back(fx);
    if (recent.size() > kMemory) {
      recent.pop_front();
      if (recent.front() - fx <= kStall * std::abs(recent.front())) break;
    }
    gmax = max_abs(g);
    if (gmax == 0.0) break;  // a flat point: nothing left to descend
    const double longest = kLongestStep * extent / gmax;
    alpha = sy > 0.0 ? std::clamp(ss / sy, 1e-12 * longest, longest) : longest;
  }
}

}  // namespace mirsplan

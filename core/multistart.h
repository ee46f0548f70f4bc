// The default optimiser: the cost is flat outside the organs and has many
// basins inside them, so one local search from one start is at the mercy of
// that start. This ranks several starts (x0, the planner's seeds such as the
// straight line, and random points in the box) by their cost, then runs the
// projected-gradient descent from the best few, in parallel when the caller
// hands in a runner; then hops: descents from random moves around the best
// point, for up to `restarts` rounds while they improve it. Each descent has
// a fixed share of the evaluation budget, the random points come from the
// seed in a fixed order and the descents merge in order, so the result does
// not depend on the number of threads (a time limit aside).
#pragma once

#include "core/optimizer.h"

namespace mirsplan {

class Multistart final : public Optimizer {
 public:
  const char* name() const override { return "multistart"; }
  OptimizerResult minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                           const OptimizerControl& control) const override;

  static constexpr int kDescents = 4;  // first round, at least: x0 and the best-ranked starts
  static constexpr int kDimensionsPerDescent = 2;  // more in higher dimensions: one per two
  static constexpr int kRandomStartsPerRestart = 2;  // random starts ranked: 2 x options.restarts
  static constexpr int kHops = 2;              // later rounds: moves around the best point
  static constexpr double kHopFraction = 0.1;  // of the box's side, at most, per coordinate
  static constexpr double kProgress = 1e-3;    // a round must lower the best by this fraction
};

}  // namespace mirsplan

// The default optimiser. The cost is flat outside the organs and has many
// basins inside them, so one local search from one start is at the mercy of
// that start. This one searches in rounds of projected-gradient descents
// (projected_gradient.h), in parallel when the caller hands in a runner:
//  1. explore: short descents from x0, the planner's seeds (the straight
//     line, ...) and a Latin hypercube of random points over the box;
//  2. settle: full descents from the best few distinct points reached;
//  3. refine: rounds of hops (descents from random moves around the best
//     point, at scales that cycle) plus the next-best explored point, until
//     `restarts` rounds in a row improve the best by less than 0.1 %, or the
//     evaluation budget or the time limit ends.
// Every descent has a fixed cap of evaluations, the random points come from
// the seed in a fixed order and the descents merge in order, so the result
// does not depend on the number of threads, and a larger budget or more
// restarts only continue the same search: the result is never worse (a
// time limit aside, which stops by the clock). With options.warm_start (x0
// is a previous plan) the search settles x0 and refines, without exploring.
#pragma once

#include <mirsplan/optimizer.h>

namespace mirsplan {

class Multistart final : public Optimizer {
 public:
  const char* name() const override { return "multistart"; }
  OptimizerResult minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                           const RunControl& control) const override;

  // Explore: this many random starts, plus per dimension.
  static constexpr int kRandomStarts = 8;
  static constexpr int kRandomStartsPerDimension = 2;
  static constexpr long kExploreEvaluations = 24;  // per short descent
  static constexpr long kSettleEvaluations = 400;  // per full descent
  static constexpr int kSettled = 4;               // at least; more in higher dimensions
  static constexpr int kDimensionsPerSettled = 2;
  static constexpr double kDistinct = 0.01;   // of the box's side: closer points are one
  static constexpr int kHops = 2;             // per refine round, besides the next-best point
  static constexpr double kProgress = 1e-3;   // a round must lower the best by this fraction
  static constexpr double kPolishBox = 0.02;  // polish within this fraction of the box's side
  static constexpr long kPolishEvaluationsPerDimension = 20;
};

}  // namespace mirsplan

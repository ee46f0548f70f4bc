// IPOP-CMA-ES (Auger & Hansen 2005, "A restart CMA evolution strategy with
// increasing population size"): the covariance matrix adaptation evolution
// strategy with full covariance, rank-one and rank-mu updates and cumulative
// step-size adaptation (the parameters of Hansen's tutorial, arXiv:1604.00772,
// positive weights only), restarted with a doubled population from a random
// point of the box whenever a run stops (TolX, TolFun, condition, TolUpX),
// until the budget ends. The first run starts at x0.
//
// It searches the box scaled to the unit cube, so sigma0 = kInitialStep of each
// side. Box: every sample is clamped into the box before it is evaluated and
// the clamped point is the one the update uses (repair, "Lamarckian"), so the
// mean and every trial point stay inside. Derivative-free; one thread; the
// samples come from the seed's own stream (core/random.h), so a seed gives one
// result.
#pragma once

#include <mirsplan/optimizer.h>

namespace mirsplan {

class Cmaes final : public Optimizer {
 public:
  const char* name() const override { return "cmaes"; }
  OptimizerResult minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                           const RunControl& control) const override;

  static constexpr double kInitialStep = 0.3;    // sigma0, as a fraction of each box side
  static constexpr double kMaxCondition = 1e14;  // of C: a run stops beyond it
  static constexpr double kMaxSpread = 10.0;  // sigma * max D, in box sides: a run stops beyond it
  static constexpr double kFlat = 1e-12;      // TolFun, relative to 1 + |best|
  static constexpr int kMaxPopulation = 1 << 16;  // the doubling stops here
};

}  // namespace mirsplan

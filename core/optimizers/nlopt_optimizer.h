// NLopt's global methods (libnlopt, S. G. Johnson) behind the Optimizer
// interface, as the alternatives a user would reach for:
//   "nlopt:mlsl"    multi-level single-linkage (Kan & Timmer 1987) on a Sobol
//                   sequence, with local searches on G's gradient by MMA (Svanberg
//                   2002; L-BFGS often failed on G's kinks, which ends MLSL);
//   "nlopt:crs2-lm" controlled random search with local mutation (Kaelo & Ali 2006);
//   "nlopt:isres"   improved stochastic ranking evolution strategy (Runarsson & Yao 2005);
//   "nlopt:esch"    the evolutionary algorithm of da Silva Santos et al. (2010).
// x0 is evaluated first; every trial point is clamped into the box; the
// EvaluationTracker keeps the budgets and stops NLopt (nlopt_force_stop).
// NLopt's random stream is process-wide state, seeded from options.seed
// before each run, so NLopt runs take turns: one at a time per process.
#pragma once

#include <memory>
#include <string>

#include <mirsplan/optimizer.h>

namespace mirsplan {

class NloptOptimizer final : public Optimizer {
 public:
  enum class Algorithm { mlsl, crs2_lm, isres, esch };

  explicit NloptOptimizer(Algorithm algorithm) : algorithm_(algorithm) {}
  const char* name() const override;
  OptimizerResult minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                           const RunControl& control) const override;

  // The method for an "nlopt:..." name; nullptr for any other name.
  static std::unique_ptr<Optimizer> make(const std::string& name);

  // The local search's relative tolerance on G (MLSL), beside options.tolerance on x.
  static constexpr double kLocalRelativeTolerance = 1e-6;

 private:
  Algorithm algorithm_;
};

}  // namespace mirsplan

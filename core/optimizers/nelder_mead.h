// The paper's optimiser: downhill simplex (Nelder & Mead 1965) over the
// interior control points, initial simplex x0 + λ_j e_j (paper eq. 9),
// rebuilt around the best point after convergence (restarts) until a
// restart no longer improves or a budget runs out. Trial points are
// projected into the box.
#pragma once

#include <mirsplan/optimizer.h>

namespace mirsplan {

class NelderMead final : public Optimizer {
 public:
  const char* name() const override { return "nelder-mead"; }
  OptimizerResult minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                           const RunControl& control) const override;

  // λ_j as a fraction of the box's extent along coordinate j.
  static constexpr double kStepFraction = 0.2;
};

}  // namespace mirsplan

// Local descent inside the box: the spectral projected gradient method
// (Birgin, Martínez & Raydan 2000): steps P(x - α g) - x with the
// Barzilai–Borwein step length α and a non-monotone Armijo line search, which
// tolerates the kinks of G where the deepest part or contact face switches.
#pragma once

#include <vector>

#include <mirsplan/optimizer.h>

namespace mirsplan {

// Descends from `start` until a step shrinks below `tolerance` (mm), the line
// search fails or a budget of `f` runs out. The best point is kept by `f`.
void projected_gradient_descent(const OptimizationProblem& problem, EvaluationTracker& f,
                                std::vector<double> start, double tolerance);

}  // namespace mirsplan

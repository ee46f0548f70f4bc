#include <algorithm>
#include <limits>

#include <mirsplan/optimizer.h>

#include "optimizers/cmaes.h"
#include "optimizers/multistart.h"
#include "optimizers/nelder_mead.h"
#include "optimizers/nlopt_optimizer.h"

namespace mirsplan {

std::unique_ptr<Optimizer> make_optimizer(const std::string& name) {
  if (name == "multistart") return std::make_unique<Multistart>();
  if (name == "nelder-mead") return std::make_unique<NelderMead>();
  if (name == "cmaes") return std::make_unique<Cmaes>();
  if (auto nlopt = NloptOptimizer::make(name)) return nlopt;
  return nullptr;
}

const std::vector<std::string>& optimizer_names() {
  static const std::vector<std::string> names = {"multistart", "nelder-mead",   "cmaes",
                                                 "nlopt:mlsl", "nlopt:crs2-lm", "nlopt:isres",
                                                 "nlopt:esch"};
  return names;
}

void OptimizationProblem::clamp_into_box(std::vector<double>& x) const {
  for (int j = 0; j < dimension; ++j) x[j] = std::clamp(x[j], lower[j], upper[j]);
}

double elapsed_ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

EvaluationTracker::EvaluationTracker(const OptimizationProblem& problem,
                                     const OptimizerOptions& options, const RunControl& control,
                                     std::chrono::steady_clock::time_point start)
    : problem_(problem),
      options_(options),
      control_(control),
      start_(start),
      best_cost_(std::numeric_limits<double>::infinity()),
      initial_cost_(std::numeric_limits<double>::quiet_NaN()),
      best_x_(problem.x0) {}

bool EvaluationTracker::should_stop() const {
  return cancelled_ || timed_out_ || evaluations_ >= options_.max_evaluations;
}

double EvaluationTracker::evaluate(const double* x, double* gradient) {
  // The budgets are checked before every evaluation, so a cancel or a time
  // limit takes effect within one cost evaluation.
  if (control_.cancel && control_.cancel->cancelled()) cancelled_ = true;
  const double elapsed_ms = elapsed_ms_since(start_);
  // The first evaluation (x0) always runs, so there is a best-so-far to return.
  if (evaluations_ > 0 && options_.time_limit_ms && elapsed_ms >= *options_.time_limit_ms)
    timed_out_ = true;
  if (evaluations_ > 0 && should_stop()) return std::numeric_limits<double>::infinity();
  const double f = gradient ? problem_.objective_with_gradient(x, gradient) : problem_.objective(x);
  if (++evaluations_ == 1) initial_cost_ = f;
  if (f < best_cost_) {
    best_cost_ = f;
    best_x_.assign(x, x + problem_.dimension);
    convergence_.push_back({evaluations_, f});
  }
  if (control_.progress) control_.progress({evaluations_, best_cost_, restarts_, elapsed_ms});
  return f;
}

OptimizerResult EvaluationTracker::result() const {
  OptimizerResult r;
  r.x = best_x_;
  r.cost = best_cost_;
  r.initial_cost = initial_cost_;
  r.evaluations = evaluations_;
  r.restarts = restarts_;
  r.cancelled = cancelled_;
  r.timed_out = timed_out_;
  r.convergence = convergence_;
  return r;
}

}  // namespace mirsplan

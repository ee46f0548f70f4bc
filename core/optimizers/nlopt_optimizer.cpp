#include "optimizers/nlopt_optimizer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>

#include <nlopt.h>

namespace mirsplan {
namespace {

struct Method {
  const char* name;
  NloptOptimizer::Algorithm algorithm;
  nlopt_algorithm nlopt;
};

constexpr Method kMethods[] = {
    {"nlopt:mlsl", NloptOptimizer::Algorithm::mlsl, NLOPT_G_MLSL_LDS},
    {"nlopt:crs2-lm", NloptOptimizer::Algorithm::crs2_lm, NLOPT_GN_CRS2_LM},
    {"nlopt:isres", NloptOptimizer::Algorithm::isres, NLOPT_GN_ISRES},
    {"nlopt:esch", NloptOptimizer::Algorithm::esch, NLOPT_GN_ESCH},
};

const Method& method(NloptOptimizer::Algorithm algorithm) {
  for (const Method& m : kMethods)
    if (m.algorithm == algorithm) return m;
  throw std::logic_error("unknown NLopt algorithm");
}

// nlopt_srand seeds one stream for the whole process (thread-local in some
// builds, global in others): runs take turns so a seed gives one result.
std::mutex& nlopt_turn() {
  static std::mutex turn;
  return turn;
}

using Opt = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

// What NLopt's callback needs: the tracker, the box, and one point whose cost
// is known already (the run's start), so it is not evaluated twice.
struct Run {
  const OptimizationProblem& problem;
  EvaluationTracker& tracker;
  nlopt_opt opt = nullptr;
  std::vector<double> known_x;
  double known_f = 0.0;
  std::vector<double> x;  // the clamped trial point
  std::exception_ptr error;
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  Run& run = *static_cast<Run*>(data);
  try {
    // NLopt's methods keep to the bounds up to rounding; clamping makes it certain.
    run.x.assign(x, x + n);
    run.problem.clamp_into_box(run.x);
    if (!gradient && run.x == run.known_x) return run.known_f;
    const double f = gradient ? run.tracker(run.x.data(), gradient) : run.tracker(run.x.data());
    if (run.tracker.should_stop()) {
      nlopt_force_stop(run.opt);
      // A call refused by a spent budget leaves the gradient unwritten.
      if (gradient && std::isinf(f)) std::fill(gradient, gradient + n, 0.0);
    }
    return f;
  } catch (...) {
    run.error = std::current_exception();
    nlopt_force_stop(run.opt);
    if (gradient) std::fill(gradient, gradient + n, 0.0);
    return HUGE_VAL;
  }
}

void check(nlopt_result status, const char* what) {
  if (status == NLOPT_OUT_OF_MEMORY) throw std::bad_alloc();
  if (status < 0) throw std::invalid_argument(std::string("NLopt rejected ") + what);
}

Opt make_opt(NloptOptimizer::Algorithm algorithm, const OptimizationProblem& problem,
             const OptimizerOptions& options, long budget, Run& run) {
  const auto n = static_cast<unsigned>(problem.dimension);
  Opt opt(nlopt_create(method(algorithm).nlopt, n), nlopt_destroy);
  if (!opt) throw std::bad_alloc();
  if (algorithm == NloptOptimizer::Algorithm::mlsl) {
    Opt local(nlopt_create(NLOPT_LD_MMA, n), nlopt_destroy);
    if (!local) throw std::bad_alloc();
    check(nlopt_set_xtol_abs1(local.get(), options.tolerance), "the local tolerance");
    check(nlopt_set_ftol_rel(local.get(), NloptOptimizer::kLocalRelativeTolerance),
          "the local tolerance");
    check(nlopt_set_local_optimizer(opt.get(), local.get()), "the local optimiser");  // copies it
  }
  check(nlopt_set_lower_bounds(opt.get(), problem.lower.data()), "the box");
  check(nlopt_set_upper_bounds(opt.get(), problem.upper.data()), "the box");
  check(nlopt_set_min_objective(opt.get(), objective, &run), "the objective");
  // No tolerance for the global search: CRS2-LM would stop at the first
  // improvement of the best point by less than it, with most of the budget left.
  // The tracker keeps the budget and stops NLopt; NLopt's own count (which
  // also takes the calls answered from the known point) is only a backstop.
  check(nlopt_set_maxeval(opt.get(), static_cast<int>(std::min<long>(2 * budget + 1, INT_MAX))),
        "the budget");
  return opt;
}

}  // namespace

const char* NloptOptimizer::name() const { return method(algorithm_).name; }

std::unique_ptr<Optimizer> NloptOptimizer::make(const std::string& name) {
  for (const Method& m : kMethods)
    if (name == m.name) return std::make_unique<NloptOptimizer>(m.algorithm);
  return nullptr;
}

OptimizerResult NloptOptimizer::minimize(const OptimizationProblem& problem,
                                         const OptimizerOptions& options,
                                         const RunControl& control) const {
  if (algorithm_ == Algorithm::mlsl && !problem.objective_with_gradient)
    throw std::invalid_argument(
        "nlopt:mlsl needs the objective's gradient (objective_with_gradient)");
  EvaluationTracker tracker(problem, options, control);
  std::vector<double> x0 = problem.x0;
  problem.clamp_into_box(x0);
  const double f0 = tracker(x0.data());
  if (problem.dimension == 0) return tracker.result();

  std::lock_guard<std::mutex> turn(nlopt_turn());
  nlopt_srand(options.seed);
  Run run{problem, tracker, nullptr, x0, f0, x0, nullptr};
  // A run that fails before the budget ends (MLSL gives up when a local
  // search fails) is followed by another from the best point.
  while (!tracker.should_stop()) {
    const long before = tracker.evaluations();
    Opt opt = make_opt(algorithm_, problem, options, options.max_evaluations - before, run);
    run.opt = opt.get();
    run.known_x = tracker.best_x();
    run.known_f = tracker.best_cost();
    std::vector<double> x = run.known_x;
    double f = 0.0;
    const nlopt_result status = nlopt_optimize(opt.get(), x.data(), &f);
    if (run.error) std::rethrow_exception(run.error);
    if (status == NLOPT_OUT_OF_MEMORY) throw std::bad_alloc();
    if (status == NLOPT_INVALID_ARGS) throw std::invalid_argument("NLopt rejected the problem");
    if (status > 0 || status == NLOPT_FORCED_STOP || tracker.evaluations() == before) break;
    tracker.note_restart();
  }
  return tracker.result();
}

}  // namespace mirsplan

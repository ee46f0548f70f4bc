// Optimisers behind one interface, chosen by name (like OMPL's planners).
// They minimise a box-bounded function; the planner maps control points to it.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mirsplan/run_control.h>

namespace mirsplan {

enum class InitialTrajectory { random, straight };

// "multistart": projected-gradient descent from several starts in parallel
// (the default). "nelder-mead": the paper's downhill simplex.
constexpr const char* kDefaultMethod = "multistart";

struct OptimizerOptions {
  std::string method = kDefaultMethod;
  InitialTrajectory initial = InitialTrajectory::random;
  std::uint64_t seed = 1;
  long max_evaluations = 5000;
  int restarts = 5;  // nelder-mead: simplex rebuilds; multistart: idle rounds before it stops
  double tolerance = 1e-2;  // step or simplex size (mm) that counts as converged
  std::optional<double> time_limit_ms;
  // x0 is a previous plan's curve (a warm re-plan; set by the planner): a
  // method may then search mostly near x0 instead of exploring the box.
  bool warm_start = false;
};

struct ConvergencePoint {
  long evaluation = 0;
  double cost = 0.0;
};

struct OptimizationProblem {
  int dimension = 0;
  std::function<double(const double*)> objective;
  // The objective and its gradient (dimension numbers into the second
  // argument), for the gradient methods; may be approximate.
  std::function<double(const double*, double*)> objective_with_gradient;
  // A cheaper stand-in for objective_with_gradient with about the same
  // basins (G on fewer samples), for exploring; optional. Its values compare
  // only with each other, never with the objective's.
  std::function<double(const double*, double*)> coarse_objective_with_gradient;
  std::vector<double> lower, upper;  // the box, per coordinate
  std::vector<double> x0;            // starting point, inside the box
  // Further starting points worth trying (inside the box), best guess first.
  std::vector<std::vector<double>> seeds;

  // Clamps x (dimension numbers) coordinatewise into [lower, upper]: how the
  // planner and every method keep their points inside the box (docs/model.md, item 7).
  void clamp_into_box(std::vector<double>& x) const;
};

struct OptimizerResult {
  std::vector<double> x;
  double cost = 0.0;
  double initial_cost = 0.0;
  long evaluations = 0;
  int restarts = 0;
  bool cancelled = false;
  bool timed_out = false;
  std::vector<ConvergencePoint> convergence;  // every improvement of the best cost
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual const char* name() const = 0;
  // Never returns a cost above f(x0); keeps every trial point inside the box.
  virtual OptimizerResult minimize(const OptimizationProblem& problem,
                                   const OptimizerOptions& options,
                                   const RunControl& control) const = 0;
};

std::unique_ptr<Optimizer> make_optimizer(const std::string& name);  // nullptr if unknown

// Milliseconds of steady-clock time since `start`, for the time limits.
double elapsed_ms_since(std::chrono::steady_clock::time_point start);
const std::vector<std::string>& optimizer_names();

// Counts evaluations, keeps the best point, the convergence history and the
// budgets (evaluations, time, cancellation) for any optimiser.
class EvaluationTracker {
 public:
  // `start` is when the time limit began to run (by default: now).
  EvaluationTracker(const OptimizationProblem& problem, const OptimizerOptions& options,
                    const RunControl& control,
                    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now());
  // Evaluates f(x); returns +inf without evaluating once a budget is spent.
  double operator()(const double* x) { return evaluate(x, nullptr); }
  // Evaluates f(x) and its gradient (problem.objective_with_gradient).
  double operator()(const double* x, double* gradient) { return evaluate(x, gradient); }
  bool should_stop() const;
  void note_restart() { ++restarts_; }
  long evaluations() const { return evaluations_; }
  OptimizerResult result() const;
  double best_cost() const { return best_cost_; }
  const std::vector<double>& best_x() const { return best_x_; }

 private:
  double evaluate(const double* x, double* gradient);

  const OptimizationProblem& problem_;
  const OptimizerOptions options_;  // copies: a tracker may outlive the caller's temporaries
  const RunControl control_;
  std::chrono::steady_clock::time_point start_;
  long evaluations_ = 0;
  int restarts_ = 0;
  bool cancelled_ = false;
  bool timed_out_ = false;
  double best_cost_;
  double initial_cost_;
  std::vector<double> best_x_;
  std::vector<ConvergencePoint> convergence_;
};

}  // namespace mirsplan

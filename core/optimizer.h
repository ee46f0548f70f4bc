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

#include "core/cancellation.h"

namespace mirsplan {

enum class InitialTrajectory { random, straight };

struct OptimizerOptions {
  std::string method = "nelder-mead";
  InitialTrajectory initial = InitialTrajectory::random;
  std::uint64_t seed = 1;
  long max_evaluations = 5000;
  int restarts = 5;                    // simplex rebuilds after convergence, at most
  double tolerance = 1e-2;             // simplex size (mm) that counts as converged
  std::optional<double> time_limit_ms;
};

struct ConvergencePoint {
  long evaluation = 0;
  double cost = 0.0;
};

struct Progress {
  long evaluations = 0;
  double best_cost = 0.0;
  int restarts = 0;
  double elapsed_ms = 0.0;
};

struct OptimizationProblem {
  int dimension = 0;
  std::function<double(const double*)> objective;
  std::vector<double> lower, upper;  // the box, per coordinate
  std::vector<double> x0;            // starting point, inside the box
};

struct OptimizerControl {
  std::function<void(const Progress&)> progress;  // called after every evaluation
  const CancellationToken* cancel = nullptr;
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
                                   const OptimizerControl& control) const = 0;
};

std::unique_ptr<Optimizer> make_optimizer(const std::string& name);  // nullptr if unknown
const std::vector<std::string>& optimizer_names();

// Counts evaluations, keeps the best point, the convergence history and the
// budgets (evaluations, time, cancellation) for any optimiser.
class EvaluationTracker {
 public:
  EvaluationTracker(const OptimizationProblem& problem, const OptimizerOptions& options,
                    const OptimizerControl& control);
  // Evaluates f(x); returns +inf without evaluating once a budget is spent.
  double operator()(const double* x);
  bool should_stop() const;
  void note_restart() { ++restarts_; }
  OptimizerResult result() const;
  double best_cost() const { return best_cost_; }
  const std::vector<double>& best_x() const { return best_x_; }

 private:
  const OptimizationProblem& problem_;
  const OptimizerOptions& options_;
  const OptimizerControl& control_;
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

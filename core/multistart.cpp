#include "core/multistart.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <numeric>

#include "core/projected_gradient.h"
#include "core/random.h"

namespace mirsplan {
namespace {

std::vector<std::vector<double>> candidate_starts(const OptimizationProblem& p, const OptimizerOptions& o) {
  std::vector<std::vector<double>> starts{p.x0};
  for (const auto& seed : p.seeds) starts.push_back(seed);
  // Random points drawn from their own stream, so x0 (drawn by the planner
  // from the same seed) is not repeated.
  Random random(o.seed ^ 0x9E3779B97F4A7C15ull);
  for (int r = 0; r < Multistart::kRandomStartsPerRestart * o.restarts; ++r) {
    std::vector<double> x(p.dimension);
    for (int j = 0; j < p.dimension; ++j) x[j] = random.uniform(p.lower[j], p.upper[j]);
    starts.push_back(std::move(x));
  }
  for (auto& x : starts)
    for (int j = 0; j < p.dimension; ++j) x[j] = std::clamp(x[j], p.lower[j], p.upper[j]);
  return starts;
}

// Serialises the progress of parallel descents into one stream of totals.
class ProgressMerger {
 public:
  ProgressMerger(const OptimizerControl& control, int descents, long offset, int restarts, double best)
      : control_(control), evaluations_(descents, 0), offset_(offset), restarts_(restarts), best_(best) {}
  std::function<void(const Progress&)> for_descent(int i) {
    if (!control_.progress) return {};
    return [this, i](const Progress& p) {
      std::lock_guard<std::mutex> lock(mutex_);
      evaluations_[i] = p.evaluations;
      best_ = std::min(best_, p.best_cost);
      const long total = offset_ + std::accumulate(evaluations_.begin(), evaluations_.end(), 0L);
      control_.progress({total, best_, restarts_, p.elapsed_ms});
    };
  }

 private:
  const OptimizerControl& control_;
  std::mutex mutex_;
  std::vector<long> evaluations_;
  long offset_;
  int restarts_;
  double best_;
};

}  // namespace

OptimizerResult Multistart::minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                                     const OptimizerControl& control) const {
  if (!problem.objective_with_gradient)
    throw std::invalid_argument("multistart needs the objective's gradient (objective_with_gradient)");
  const auto started = std::chrono::steady_clock::now();
  // Ranking: one evaluation per start, x0 first (so its cost is the initial one).
  EvaluationTracker ranking(problem, options, control, started);
  if (problem.dimension == 0) {  // nothing to optimise: x0 is the answer
    ranking(problem.x0.data());
    return ranking.result();
  }
  const auto starts = candidate_starts(problem, options);
  std::vector<double> costs;
  for (const auto& x : starts) costs.push_back(ranking(x.data()));
  OptimizerResult result = ranking.result();
  if (ranking.should_stop()) return result;

  // x0 is the caller's own start and always descended from; the other
  // descents start from the best-ranked of the rest.
  std::vector<int> order(starts.size() - 1);
  std::iota(order.begin(), order.end(), 1);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  std::vector<std::vector<double>> best_starts{starts[0]};
  const int descents = std::max(kDescents, problem.dimension / kDimensionsPerDescent);
  for (int i = 0; i + 1 < std::min<int>(descents, static_cast<int>(starts.size())); ++i)
    best_starts.push_back(starts[order[i]]);

  const SerialRunner serial;
  const TaskRunner& runner = control.runner ? *control.runner : serial;
  // One round: a descent from each point, in parallel; merged in order, so
  // the outcome is the same for any thread count. True when the best improved.
  auto round = [&](const std::vector<std::vector<double>>& from) {
    const long left = options.max_evaluations - result.evaluations;
    if (left <= 0 || result.cancelled || result.timed_out) return false;
    // Fewer descents than points when the budget cannot give each one evaluation.
    const int n = static_cast<int>(std::min<long>(static_cast<long>(from.size()), left));
    OptimizerOptions share = options;
    share.max_evaluations = left / n;
    ProgressMerger merger(control, n, result.evaluations, result.restarts, result.cost);
    std::vector<OptimizerResult> found(n);
    runner.run(n, [&](int i) {
      // A cancel or the time limit may have come while earlier descents ran.
      if (control.cancel && control.cancel->cancelled()) return void(found[i].cancelled = true);
      if (options.time_limit_ms && elapsed_ms_since(started) >= *options.time_limit_ms)
        return void(found[i].timed_out = true);
      OptimizerControl own{merger.for_descent(i), control.cancel, nullptr};
      EvaluationTracker tracker(problem, share, own, started);
      projected_gradient_descent(problem, tracker, from[i], options.tolerance);
      found[i] = tracker.result();
    });
    const double before = result.cost;
    double history_best = result.cost;
    for (const OptimizerResult& r : found) {
      for (const ConvergencePoint& c : r.convergence)
        if (c.cost < history_best) {
          history_best = c.cost;
          result.convergence.push_back({result.evaluations + c.evaluation, c.cost});
        }
      if (r.evaluations > 0 && r.cost < result.cost) {
        result.cost = r.cost;
        result.x = r.x;
      }
      result.evaluations += r.evaluations;
      result.cancelled = result.cancelled || r.cancelled;
      result.timed_out = result.timed_out || r.timed_out;
    }
    return result.cost < before - kProgress * std::abs(before);
  };
  round(best_starts);
  // Basin hopping: descend again from random moves around the best point
  // while that still pays off.
  Random hop(options.seed ^ 0xD1B54A32D192ED03ull);
  for (int r = 0; r < options.restarts; ++r) {
    std::vector<std::vector<double>> moved(kHops, result.x);
    for (auto& x : moved)
      for (int j = 0; j < problem.dimension; ++j) {
        const double reach = kHopFraction * (problem.upper[j] - problem.lower[j]);
        x[j] = std::clamp(x[j] + hop.uniform(-reach, reach), problem.lower[j], problem.upper[j]);
      }
    ++result.restarts;
    if (!round(moved)) break;
  }
  return result;
}

}  // namespace mirsplan

#include "optimizers/multistart.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include <mirsplan/random.h>

#include "optimizers/nelder_mead.h"
#include "optimizers/projected_gradient.h"

namespace mirsplan {
namespace {

using Point = std::vector<double>;

// Hop reach per coordinate, as a fraction of the box's side; round r uses
// kHopScales[r % 3], so refinement alternates between nearby and far basins.
constexpr double kHopScales[] = {0.1, 0.03, 0.3};

// A Latin hypercube over the box: along each coordinate the points fall in
// distinct strata, so few points still cover every coordinate's range.
std::vector<Point> latin_hypercube(const OptimizationProblem& p, int count, Random& random) {
  std::vector<Point> points(count, Point(p.dimension));
  std::vector<int> strata(count);
  for (int j = 0; j < p.dimension; ++j) {
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = count - 1; i > 0; --i) std::swap(strata[i], strata[random.next() % (i + 1)]);
    const double width = (p.upper[j] - p.lower[j]) / count;
    for (int i = 0; i < count; ++i)
      points[i][j] = p.lower[j] + width * (strata[i] + random.uniform());
  }
  return points;
}

// Serialises the progress of parallel descents into one stream of totals.
class ProgressMerger {
 public:
  // `costs`: whether the descents' costs are the objective's (not a stand-in's).
  ProgressMerger(const RunControl& control, int descents, long offset, int restarts, double best,
                 bool costs)
      : control_(control),
        evaluations_(descents, 0),
        offset_(offset),
        restarts_(restarts),
        best_(best),
        costs_(costs) {}
  std::function<void(const Progress&)> for_descent(int i) {
    if (!control_.progress) return {};
    return [this, i](const Progress& p) {
      std::lock_guard<std::mutex> lock(mutex_);
      evaluations_[i] = p.evaluations;
      if (costs_) best_ = std::min(best_, p.best_cost);
      const long total = offset_ + std::accumulate(evaluations_.begin(), evaluations_.end(), 0L);
      control_.progress({total, best_, restarts_, p.elapsed_ms});
    };
  }

 private:
  const RunControl& control_;
  std::mutex mutex_;
  std::vector<long> evaluations_;
  long offset_;
  int restarts_;
  double best_;
  bool costs_;
};

struct Reached {
  Point x;
  double cost = INFINITY;
};

// One minimize() call: the merged result and the rounds that build it.
class Search {
 public:
  Search(const OptimizationProblem& p, const OptimizerOptions& o, const RunControl& c,
         std::chrono::steady_clock::time_point started, OptimizerResult ranked)
      : p_(p), coarse_(p), o_(o), c_(c), started_(started), result_(std::move(ranked)) {
    if (p.coarse_objective_with_gradient) {
      coarse_.objective_with_gradient = p.coarse_objective_with_gradient;
      coarse_.objective = [f = p.coarse_objective_with_gradient](const double* x) {
        return f(x, nullptr);
      };
    }
  }

  bool over() const {
    return result_.cancelled || result_.timed_out || result_.evaluations >= o_.max_evaluations;
  }

  // A descent from each point with at most `cap` evaluations each (an even
  // share of what is left when that is less), in parallel, merged in order.
  // `coarse` descends on the problem's cheaper stand-in: the points reached
  // and their costs come back, but only the evaluations count towards the result.
  std::vector<Reached> descend(const std::vector<Point>& from, long cap, bool coarse = false) {
    coarse = coarse && static_cast<bool>(p_.coarse_objective_with_gradient);
    const long left = o_.max_evaluations - result_.evaluations;
    if (from.empty() || left <= 0 || result_.cancelled || result_.timed_out) return {};
    // Fewer descents than points when the budget cannot give each one evaluation.
    const int n = static_cast<int>(std::min<long>(static_cast<long>(from.size()), left));
    OptimizerOptions share = o_;
    share.max_evaluations = std::min(cap, left / n);
    ProgressMerger merger(c_, n, result_.evaluations, result_.restarts, result_.cost, !coarse);
    std::vector<OptimizerResult> found(n);
    const SerialRunner serial;
    (c_.runner ? *c_.runner : serial).run(n, [&](int i) {
      // A cancel or the time limit may have come while earlier descents ran.
      if (c_.cancel && c_.cancel->cancelled()) return void(found[i].cancelled = true);
      if (o_.time_limit_ms && elapsed_ms_since(started_) >= *o_.time_limit_ms)
        return void(found[i].timed_out = true);
      RunControl own{merger.for_descent(i), c_.cancel, nullptr};
      const OptimizationProblem& problem = coarse ? coarse_ : p_;
      EvaluationTracker tracker(problem, share, own, started_);
      projected_gradient_descent(problem, tracker, from[i], o_.tolerance);
      found[i] = tracker.result();
    });
    std::vector<Reached> reached;
    for (const OptimizerResult& r : found) {
      if (r.evaluations > 0) reached.push_back({r.x, r.cost});
      merge(r, !coarse);
    }
    return reached;
  }

  // The best `count` of `reached` that lie apart from each other; the rest
  // that are apart from those, best first, into `rest`.
  std::vector<Point> distinct_best(std::vector<Reached> reached, int count,
                                   std::vector<Point>& rest) const {
    std::stable_sort(reached.begin(), reached.end(),
                     [](const Reached& a, const Reached& b) { return a.cost < b.cost; });
    std::vector<Point> chosen;
    for (Reached& r : reached) {
      const bool near =
          std::any_of(chosen.begin(), chosen.end(), [&](const Point& c) { return same(c, r.x); });
      if (!near && static_cast<int>(chosen.size()) < count)
        chosen.push_back(std::move(r.x));
      else if (!near)
        rest.push_back(std::move(r.x));
    }
    return chosen;
  }

  OptimizerResult& result() { return result_; }

  // Nelder–Mead from the best point, within `fraction` of the box's side of
  // it, for at most `cap` evaluations (serial: it is one short walk).
  void polish(double fraction, long cap) {
    OptimizationProblem near = p_;
    near.x0 = result_.x;
    for (int j = 0; j < p_.dimension; ++j) {
      const double reach = fraction * (p_.upper[j] - p_.lower[j]);
      near.lower[j] = std::max(p_.lower[j], result_.x[j] - reach);
      near.upper[j] = std::min(p_.upper[j], result_.x[j] + reach);
    }
    OptimizerOptions share = o_;
    share.max_evaluations = std::min(cap, o_.max_evaluations - result_.evaluations);
    ProgressMerger merger(c_, 1, result_.evaluations, result_.restarts, result_.cost, true);
    RunControl own{merger.for_descent(0), c_.cancel, nullptr};
    merge(NelderMead().minimize(near, share, own), true);
  }

 private:
  // Adds one run to the result, after the runs merged before it: its
  // evaluations and stops always; with `costs` (not a coarse stand-in's)
  // also its improvements of the best, into the history at their place.
  void merge(const OptimizerResult& r, bool costs) {
    if (costs) {
      double best = result_.cost;
      for (const ConvergencePoint& point : r.convergence)
        if (point.cost < best) {
          best = point.cost;
          result_.convergence.push_back({result_.evaluations + point.evaluation, point.cost});
        }
      if (r.evaluations > 0 && r.cost < result_.cost) {
        result_.cost = r.cost;
        result_.x = r.x;
      }
    }
    result_.evaluations += r.evaluations;
    result_.cancelled = result_.cancelled || r.cancelled;
    result_.timed_out = result_.timed_out || r.timed_out;
  }

  bool same(const Point& a, const Point& b) const {
    for (int j = 0; j < p_.dimension; ++j)
      if (std::abs(a[j] - b[j]) > Multistart::kDistinct * (p_.upper[j] - p_.lower[j])) return false;
    return true;
  }

  const OptimizationProblem& p_;
  OptimizationProblem coarse_;  // p_ with the coarse objective, when it has one
  const OptimizerOptions& o_;
  const RunControl& c_;
  std::chrono::steady_clock::time_point started_;
  OptimizerResult result_;
};

}  // namespace

OptimizerResult Multistart::minimize(const OptimizationProblem& problem,
                                     const OptimizerOptions& options,
                                     const RunControl& control) const {
  if (!problem.objective_with_gradient)
    throw std::invalid_argument(
        "multistart needs the objective's gradient (objective_with_gradient)");
  const auto started = std::chrono::steady_clock::now();
  // x0 first, so its cost is the initial one.
  EvaluationTracker first(problem, options, control, started);
  first(problem.x0.data());
  if (problem.dimension == 0 || first.should_stop()) return first.result();
  Search search(problem, options, control, started, first.result());

  std::vector<Point> starts{problem.x0}, rest;
  if (!options.warm_start) {
    for (const Point& seed : problem.seeds) starts.push_back(seed);
    // Drawn from their own stream: x0 came from the planner's, with the same seed.
    Random random(options.seed ^ 0x9E3779B97F4A7C15ull);
    for (Point& x : latin_hypercube(
             problem, kRandomStarts + kRandomStartsPerDimension * problem.dimension, random))
      starts.push_back(std::move(x));
  }
  for (Point& x : starts) problem.clamp_into_box(x);
  // 1-2: explore with short descents, settle the best distinct ends.
  const int settled = std::max(kSettled, problem.dimension / kDimensionsPerSettled);
  std::vector<Point> best =
      options.warm_start
          ? starts
          : search.distinct_best(search.descend(starts, kExploreEvaluations, true), settled, rest);
  search.descend(best, kSettleEvaluations);

  // 3: refine until `restarts` rounds in a row bring no progress.
  Random hop(options.seed ^ 0xD1B54A32D192ED03ull);
  OptimizerResult& result = search.result();
  std::size_t next = 0;  // the next-best explored point not settled yet
  for (int round = 0, idle = 0; idle < options.restarts && !search.over(); ++round) {
    const double scale = kHopScales[round % 3];
    std::vector<Point> from(kHops, result.x);
    for (Point& x : from) {
      for (int j = 0; j < problem.dimension; ++j) {
        const double reach = scale * (problem.upper[j] - problem.lower[j]);
        x[j] += hop.uniform(-reach, reach);
      }
      problem.clamp_into_box(x);
    }
    if (next < rest.size()) from.push_back(rest[next++]);
    ++result.restarts;
    const double before = result.cost;
    search.descend(from, kSettleEvaluations);
    idle = result.cost < before - kProgress * std::abs(before) ? 0 : idle + 1;
  }
  // 4: polish. G has kinks where contacts switch, at which the gradient's
  // steps stall a little above the bottom of the basin; a small downhill
  // simplex inside a box around the best point walks the rest.
  // A warm re-plan is interactive: it keeps to the descents, which already
  // settle a moved goal's small change, and leaves the polish out.
  if (!search.over() && !options.warm_start)
    search.polish(kPolishBox, kPolishEvaluationsPerDimension * problem.dimension);
  return result;
}

}  // namespace mirsplan

// mirsplan bench table1 --compare A,B,...: several methods on every Table I
// cell, the same scene, start, goal, entry point, box and seeds, run in one
// process in an order that rotates with the seed, so that all see the same
// machine. Per method and cell: the spread of the final G over the seeds
// (lowest, median, 90th percentile, worst), its gap to the cell's best-known
// G (tests/bench/optima/), and the median wall time.
#include <cmath>
#include <cstdio>
#include <iostream>

#include <mirsplan/planner.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/method_spec.h"
#include "clients/cli/bench/optima.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

// What a reliable search must reach in every cell, over the seeds: the 90th
// percentile within 2 % of the best-known G and the worst within 5 %; and,
// against nelder-mead, at most half its median time.
constexpr double kP90Gap = 0.02, kWorstGap = 0.05, kTimeGoal = 0.5;
constexpr const char* kTimeReference = "nelder-mead";

struct Runs {
  std::vector<double> cost, time, evaluations;
  double best = INFINITY;
  std::vector<Vec3> best_control_points;
  int best_seed = 0;
};

// A lower bound on G for any method: the first and last samples are pinned
// to the start and the goal, so G >= PD(start) + PD(goal).
double cost_floor(const Workload& workload) {
  EvaluateRequest e;
  e.entry_point = workload.request.entry_point;
  e.probe = workload.request.probe;
  e.engine = workload.request.engine;
  e.tips = {workload.request.start, workload.request.goal};
  e.use_tips = true;
  return evaluate(workload.scene, e).cost;
}

struct Tally {
  int reliable = 0, faster = 0, timed = 0, not_above_first = 0;
  double worst_p90_gap = 0.0, worst_gap = 0.0, worst_time_ratio = 0.0;
};

}  // namespace

int compare_methods(const Workload& workload, const std::vector<MethodSpec>& methods,
                    const std::vector<Cell>& cells, int seeds, bool as_json, Optima& optima) {
  const ThreadPool pool(hardware_threads());
  RunControl callbacks;
  callbacks.runner = &pool;
  const int n = static_cast<int>(methods.size());
  std::fprintf(stderr, "Table I on %s: %d method(s), seeds 1..%d, engine %s, %d thread(s)\n",
               workload.label.c_str(), n, seeds, workload.request.engine.c_str(),
               pool.concurrency());
  std::fprintf(stderr, "G >= PD(start) + PD(goal) = %.3f for any method (the ends are pinned)\n",
               cost_floor(workload));
  std::fprintf(stderr, "best-known G: %s (%zu cell(s) on record)\n", optima.path.c_str(),
               optima.cells.size());
  int reference = -1;
  for (int m = 0; m < n; ++m)
    if (methods[m].label == kTimeReference) reference = m;
  if (!as_json)
    std::printf("%6s %5s %-34s %10s %10s %10s %10s %10s %7s %7s %8s %7s %s\n", "degree", "steps",
                "method", "lowest", "median", "p90", "worst", "best_known", "gap_p90", "gap_max",
                "ms", "evals", reference >= 0 ? "ms/ms_nm" : "");
  std::vector<Tally> tally(n);
  api::json rows = api::json::array();
  for (const auto& [degree, steps] : cells) {
    PlanRequest request = workload.request;
    request.degree = degree;
    request.steps = steps;
    std::vector<Runs> runs(n);
    for (int seed = 1; seed <= seeds; ++seed)
      for (int k = 0; k < n; ++k) {
        const int m = (seed - 1 + k) % n;  // the order rotates, so no method always runs first
        request.optimizer = methods[m].apply(workload.request.optimizer);
        request.optimizer.seed = static_cast<std::uint64_t>(seed);
        const PlanResult r = plan(workload.scene, request, callbacks);
        Runs& run = runs[m];
        run.cost.push_back(r.cost);
        run.time.push_back(r.elapsed_ms);
        run.evaluations.push_back(static_cast<double>(r.evaluations));
        if (r.cost < run.best) {
          run.best = r.cost;
          run.best_control_points = r.control_points;
          run.best_seed = seed;
        }
      }
    // The cell's best run of any method goes on record if it beats the record.
    int winner = 0;
    for (int m = 1; m < n; ++m)
      if (runs[m].best < runs[winner].best) winner = m;
    if (offer_optimum(optima, degree, steps, runs[winner].best, runs[winner].best_control_points,
                      methods[winner].label + " seed " + std::to_string(runs[winner].best_seed)))
      save_optima(optima);
    const double best = optima.find(degree, steps)->cost;
    const double first_median = median(runs[0].cost);
    const double reference_time = reference >= 0 ? median(runs[reference].time) : NAN;
    for (int m = 0; m < n; ++m) {
      const Runs& run = runs[m];
      const double lowest = quantile(run.cost, 0.0), mid = median(run.cost),
                   p90 = quantile(run.cost, 0.9), worst = quantile(run.cost, 1.0),
                   time = median(run.time);
      const double p90_gap = gap(p90, best), worst_gap = gap(worst, best);
      const double time_ratio = time / reference_time;
      Tally& t = tally[m];
      t.reliable += p90_gap <= kP90Gap && worst_gap <= kWorstGap;
      t.worst_p90_gap = std::max(t.worst_p90_gap, p90_gap);
      t.worst_gap = std::max(t.worst_gap, worst_gap);
      t.not_above_first += mid <= first_median;
      if (reference >= 0) {
        ++t.timed;
        t.faster += time_ratio <= kTimeGoal;
        t.worst_time_ratio = std::max(t.worst_time_ratio, time_ratio);
      }
      if (as_json) {
        rows.push_back({{"degree", degree},
                        {"steps", steps},
                        {"method", methods[m].label},
                        {"seeds", seeds},
                        {"lowest", lowest},
                        {"median", mid},
                        {"p90", p90},
                        {"worst", worst},
                        {"best_known", best},
                        {"p90_gap", p90_gap},
                        {"worst_gap", worst_gap},
                        {"time_ms", time},
                        {"evaluations", median(run.evaluations)}});
        if (reference >= 0) rows.back()["time_ratio_to_nelder_mead"] = time_ratio;
      } else {
        std::printf("%6d %5d %-34s %10.3f %10.3f %10.3f %10.3f %10.3f %6.1f%% %6.1f%% %8.1f %7.0f",
                    degree, steps, methods[m].label.c_str(), lowest, mid, p90, worst, best,
                    100 * p90_gap, 100 * worst_gap, time, median(run.evaluations));
        if (reference >= 0) std::printf(" %8.3f", time_ratio);
        std::printf("\n");
      }
    }
    std::fflush(stdout);
  }
  if (as_json) {
    std::cout << rows.dump(1) << "\n";
    return 0;
  }
  const int count = static_cast<int>(cells.size());
  std::printf(
      "\nper method over %d cell(s), %d seed(s): reliable = p90 within %.0f%% and worst within "
      "%.0f%% "
      "of the best-known G\n",
      count, seeds, 100 * kP90Gap, 100 * kWorstGap);
  for (int m = 0; m < n; ++m) {
    const Tally& t = tally[m];
    std::printf("  %-34s reliable in %2d of %d; worst p90 gap %6.2f%%, worst gap %6.2f%%",
                methods[m].label.c_str(), t.reliable, count, 100 * t.worst_p90_gap,
                100 * t.worst_gap);
    if (m > 0)
      std::printf("; median G not above %s's in %d of %d", methods[0].label.c_str(),
                  t.not_above_first, count);
    if (t.timed && m != reference)
      std::printf("; time <= %.1f x nelder-mead's in %d of %d (worst %.3f x)", kTimeGoal, t.faster,
                  count, t.worst_time_ratio);
    std::printf("\n");
  }
  return 0;
}

}  // namespace mirsplan::cli

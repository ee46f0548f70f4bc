// mirsplan bench replan: warm re-planning after the goal moves 5 mm. Per
// Table I cell and seed: a cold plan, then at each moved goal (a) a cold plan
// and (b) a warm one from the first plan's control points, its last point
// replaced by the moved goal. Reports the median time warm/cold and the warm
// G against the best cold G at that goal over the seeds run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <mirsplan/planner.h>
#include <mirsplan/random.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/bench_workloads.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

constexpr double kMove = 5.0;                       // mm, the goal's move (issue 8, item 6)
constexpr double kTimeGoal = 0.3, kCostGap = 0.02;  // warm/cold time; warm G over the best cold G

// Move m (1, 2, ...) of the goal: kMove mm in a direction drawn uniformly on
// the sphere from Random(m), redrawn until the moved goal lies in the box.
// The same for every cell and seed, so the seeds' cold plans share a goal.
Vec3 moved_goal(const PlanRequest& request, int m) {
  Random random(static_cast<std::uint64_t>(m));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double z = random.uniform(-1.0, 1.0), phi = random.uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(1.0 - z * z);
    const Vec3 goal = request.goal + kMove * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    if (request.bounding_box.contains(goal)) return goal;
  }
  throw std::runtime_error("no goal 5 mm from the request's goal lies inside the box");
}

struct CellResult {
  int degree, steps;
  double cold_ms, warm_ms;  // medians over seeds x moves
  double cold_gap, warm_gap,
      warm_worst_gap;  // G / best cold G at the moved goal - 1: median, median, worst
  double cold_evaluations, warm_evaluations;
};

CellResult run_cell(const Scene& scene, PlanRequest request, int seeds, int moves,
                    const RunControl& callbacks) {
  std::vector<PlanResult> first;
  for (int seed = 1; seed <= seeds; ++seed) {
    request.optimizer.seed = static_cast<std::uint64_t>(seed);
    first.push_back(plan(scene, request, callbacks));
  }
  std::vector<double> cold_ms, warm_ms, cold_gap, warm_gap, cold_evals, warm_evals;
  for (int m = 1; m <= moves; ++m) {
    PlanRequest moved = request;
    moved.goal = moved_goal(request, m);
    std::vector<double> cold_cost, warm_cost;
    for (int seed = 1; seed <= seeds; ++seed) {
      moved.optimizer.seed = static_cast<std::uint64_t>(seed);
      moved.initial_control_points.clear();
      const PlanResult cold = plan(scene, moved, callbacks);
      moved.initial_control_points = first[seed - 1].control_points;
      moved.initial_control_points.back() = moved.goal;
      const PlanResult warm = plan(scene, moved, callbacks);
      cold_cost.push_back(cold.cost);
      warm_cost.push_back(warm.cost);
      cold_ms.push_back(cold.elapsed_ms);
      warm_ms.push_back(warm.elapsed_ms);
      cold_evals.push_back(static_cast<double>(cold.evaluations));
      warm_evals.push_back(static_cast<double>(warm.evaluations));
    }
    const double best = *std::min_element(cold_cost.begin(), cold_cost.end());
    for (int s = 0; s < seeds; ++s) {
      cold_gap.push_back(gap(cold_cost[s], best));  // 0, not NaN, when both are free paths
      warm_gap.push_back(gap(warm_cost[s], best));
    }
  }
  return {request.degree,          request.steps,      median(cold_ms),
          median(warm_ms),         median(cold_gap),   median(warm_gap),
          quantile(warm_gap, 1.0), median(cold_evals), median(warm_evals)};
}

}  // namespace

int bench_replan(Arguments& args) {
  std::optional<WorkloadFiles> given;
  int seeds = 5, moves = 3;
  bool as_json = false;
  return run_command(
      "bench replan",
      [&] {
        given = workload_files(args);
        seeds = static_cast<int>(args.integer("seeds", 5, 1, 1000));
        moves = static_cast<int>(args.integer("moves", 3, 1, 1000));
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        Workload workload = workload_or_example(given);
        PlanRequest& request = workload.request;
        request.initial_control_points.clear();
        const ThreadPool pool(hardware_threads());
        RunControl callbacks;
        callbacks.runner = &pool;
        std::fprintf(stderr,
                     "Warm re-planning on %s: goal moved %.0f mm, seeds 1..%d x %d move(s) per "
                     "cell, method %s, "
                     "engine %s, %d thread(s)\n",
                     workload.label.c_str(), kMove, seeds, moves, request.optimizer.method.c_str(),
                     request.engine.c_str(), pool.concurrency());
        if (!as_json)
          std::printf("%6s %6s %9s %9s %10s %9s %9s %11s %11s %11s\n", "degree", "steps", "cold_ms",
                      "warm_ms", "warm/cold", "cold_ev", "warm_ev", "cold_gap", "warm_gap",
                      "warm_worst");
        api::json rows = api::json::array();
        std::vector<double> ratios;
        int fast = 0, close = 0, close_worst = 0, cells = 0;
        for (int steps : {50, 100, 150}) {
          for (int degree = 3; degree <= 7; ++degree) {
            request.degree = degree;
            request.steps = steps;
            const CellResult c = run_cell(workload.scene, request, seeds, moves, callbacks);
            const double ratio = c.warm_ms / c.cold_ms;
            ratios.push_back(ratio);
            ++cells;
            fast += ratio <= kTimeGoal;
            close += c.warm_gap <= kCostGap;
            close_worst += c.warm_worst_gap <= kCostGap;
            if (as_json) {
              rows.push_back({{"degree", degree},
                              {"steps", steps},
                              {"cold_ms", c.cold_ms},
                              {"warm_ms", c.warm_ms},
                              {"time_ratio", ratio},
                              {"cold_evaluations", c.cold_evaluations},
                              {"warm_evaluations", c.warm_evaluations},
                              {"cold_gap", c.cold_gap},
                              {"warm_gap", c.warm_gap},
                              {"warm_worst_gap", c.warm_worst_gap}});
            } else {
              std::printf("%6d %6d %9.1f %9.1f %10.2f %9.0f %9.0f %10.2f%% %10.2f%% %10.2f%%\n",
                          degree, steps, c.cold_ms, c.warm_ms, ratio, c.cold_evaluations,
                          c.warm_evaluations, 100 * c.cold_gap, 100 * c.warm_gap,
                          100 * c.warm_worst_gap);
              std::fflush(stdout);
            }
          }
        }
        if (as_json) {
          std::cout << rows.dump(1) << "\n";
        } else {
          std::printf(
              "median warm/cold time over the cells %.2f (goal <= %.1f: %d of %d cells); warm G "
              "within "
              "%.0f%% of the best cold G: median in %d, worst in %d of %d cells\n",
              median(ratios), kTimeGoal, fast, cells, 100 * kCostGap, close, close_worst, cells);
        }
        return 0;
      });
}

}  // namespace mirsplan::cli

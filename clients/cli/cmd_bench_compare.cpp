// mirsplan bench table1 --compare A,B: both methods on every Table I cell,
// the same scene, start, goal, entry point and seeds, run alternately in one
// process so that both see the same machine; medians over seeds and the
// ratios B/A of final G and wall time.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "clients/cli/commands.h"
#include "clients/cli/inputs.h"
#include "clients/cli/statistics.h"
#include "core/planner.h"
#include "server/task_pool.h"

namespace mirsplan::cli {
namespace {

// The goals of the performance work, per cell: B's G and time against A's.
constexpr double kCostGoal = 0.7, kTimeGoal = 0.1;

struct Side {
  std::vector<double> cost, time, evaluations;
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

std::vector<std::string> method_pair(const std::string& list) {
  const auto comma = list.find(',');
  if (comma == std::string::npos) throw UsageError("--compare takes two methods: A,B");
  std::vector<std::string> names{list.substr(0, comma), list.substr(comma + 1)};
  for (std::string& name : names) {
    if (name == "DEFAULT") name = kDefaultMethod;
    if (!make_optimizer(name)) throw UsageError("unknown method '" + name + "'");
  }
  return names;
}

}  // namespace

int compare_methods(const Workload& workload, const std::string& list, int seeds, bool as_json) {
  std::vector<std::string> methods;
  try {
    methods = method_pair(list);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mirsplan bench table1: %s\n", e.what());
    return 2;
  }
  const server::TaskPool pool(server::hardware_threads());
  PlanCallbacks callbacks;
  callbacks.runner = &pool;
  std::fprintf(stderr, "Table I on %s: A = %s, B = %s, %d seed(s), engine %s, %d thread(s)\n",
               workload.label.c_str(), methods[0].c_str(), methods[1].c_str(), seeds,
               workload.request.engine.c_str(), pool.concurrency());
  const double floor = cost_floor(workload);
  std::fprintf(stderr, "G >= PD(start) + PD(goal) = %.3f for any method (the ends are pinned)\n", floor);
  if (!as_json)
    std::printf("%4s %6s %6s %12s %12s %7s %9s %9s %7s %7s %7s %s\n", "num", "degree", "steps",
                "G_A", "G_B", "G_B/A", "ms_A", "ms_B", "ms_B/A", "evals_A", "evals_B", "G_goal ms_goal");
  int unreachable = 0;
  api::json rows = api::json::array();
  int num = 0, met = 0, cost_met = 0, time_met = 0;
  double worst_cost = 0.0, worst_time = 0.0;
  for (int steps : {50, 100, 150}) {
    for (int degree = 3; degree <= 7; ++degree) {
      PlanRequest request = workload.request;
      request.degree = degree;
      request.steps = steps;
      Side side[2];
      for (int seed = 1; seed <= seeds; ++seed)
        for (int k = 0; k < 2; ++k) {
          const int m = (seed + k) % 2 == 1 ? 0 : 1;  // A first on odd seeds, B first on even ones
          request.optimizer.method = methods[m];
          request.optimizer.seed = static_cast<std::uint64_t>(seed);
          const PlanResult r = plan(workload.scene, request, callbacks);
          side[m].cost.push_back(r.cost);
          side[m].time.push_back(r.elapsed_ms);
          side[m].evaluations.push_back(static_cast<double>(r.evaluations));
        }
      const double cost[2] = {median(side[0].cost), median(side[1].cost)};
      const double time[2] = {median(side[0].time), median(side[1].time)};
      // Both at zero (a free path) is a tie, not a NaN.
      const double cost_ratio = cost[0] > 0.0 ? cost[1] / cost[0] : (cost[1] > 0.0 ? INFINITY : 1.0);
      const double time_ratio = time[1] / time[0];
      const bool cost_ok = cost_ratio <= kCostGoal, time_ok = time_ratio <= kTimeGoal;
      const bool ok = cost_ok && time_ok;
      cost_met += cost_ok;
      time_met += time_ok;
      // No method can go below the floor: then the G goal is out of reach.
      const bool reachable = kCostGoal * cost[0] >= floor;
      unreachable += !reachable;
      met += ok;
      worst_cost = std::max(worst_cost, cost_ratio);
      worst_time = std::max(worst_time, time_ratio);
      ++num;
      if (as_json) {
        rows.push_back({{"degree", degree}, {"steps", steps}, {"methods", methods},
                        {"cost", {cost[0], cost[1]}}, {"time_ms", {time[0], time[1]}},
                        {"evaluations", {median(side[0].evaluations), median(side[1].evaluations)}},
                        {"cost_ratio", cost_ratio}, {"time_ratio", time_ratio}, {"goals_met", ok},
                        {"cost_goal_reachable", reachable}, {"cost_floor", floor}});
      } else {
        std::printf("%4d %6d %6d %12.3f %12.3f %7.3f %9.0f %9.0f %7.3f %7.0f %7.0f %s %s\n", num, degree,
                    steps, cost[0], cost[1], cost_ratio, time[0], time[1], time_ratio,
                    median(side[0].evaluations), median(side[1].evaluations),
                    cost_ok ? "met   " : reachable ? "missed" : "floor ", time_ok ? "met" : "missed");
        std::fflush(stdout);
      }
    }
  }
  if (as_json) {
    std::cout << rows.dump(1) << "\n";
  } else {
    std::printf("G goal (G_B/A <= %.1f) met in %d of %d cells, out of reach (%.1f x G_A below the floor) "
                "in %d; worst G_B/A %.3f\n", kCostGoal, cost_met, num, kCostGoal, unreachable, worst_cost);
    std::printf("time goal (ms_B/A <= %.1f) met in %d of %d cells; worst ms_B/A %.3f; both in %d\n",
                kTimeGoal, time_met, num, worst_time, met);
  }
  return 0;
}

}  // namespace mirsplan::cli

// mirsplan bench table1: the paper's Table I (degree 3-7 x 50/100/150 steps)
// on a scene, median over seeds.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include <mirsplan/planner.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench.h"
#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/bench_workloads.h"
#include "clients/cli/bench/method_spec.h"
#include "clients/cli/bench/optima.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

struct Row {
  int degree, steps;
  std::string method;
  double initial_cost, cost, evaluations, time_ms;
};

Row run_cell(const Scene& scene, PlanRequest request, int degree, int steps, int seeds,
             const RunControl& callbacks) {
  request.degree = degree;
  request.steps = steps;
  std::vector<double> initial, cost, evaluations, time;
  for (int seed = 1; seed <= seeds; ++seed) {
    request.optimizer.seed = static_cast<std::uint64_t>(seed);
    const PlanResult r = plan(scene, request, callbacks);
    initial.push_back(r.initial_cost);
    cost.push_back(r.cost);
    evaluations.push_back(static_cast<double>(r.evaluations));
    time.push_back(r.elapsed_ms);
  }
  return {degree,          steps,        request.optimizer.method,
          median(initial), median(cost), median(evaluations),
          median(time)};
}

int table1(Arguments& args) {
  std::optional<WorkloadFiles> files;
  int seeds = 1;
  std::optional<std::string> method, compare;
  std::vector<MethodSpec> methods;
  std::vector<Cell> cells;
  bool as_json = false;
  return run_command(
      "bench table1",
      [&] {
        files = workload_files(args);
        seeds = static_cast<int>(args.integer("seeds", 1, 1, 1000));
        method = args.value("method");
        compare = args.value("compare");
        as_json = args.flag("json");
        cells = parse_cells(args.value("cells").value_or(""));
        args.finish();
        if (method && compare) throw UsageError("--method and --compare exclude each other");
        if (compare) methods = parse_method_list(*compare);
        if (method)
          methods = {parse_method_spec(*method)};  // the same names and settings as --compare
      },
      [&]() -> int {
        // Default: the shipped example.
        Workload workload = workload_or_example(files);
        if (compare) {
          Optima optima = load_optima(workload, optima_dir());
          return compare_methods(workload, methods, cells, seeds, as_json, optima);
        }
        PlanRequest& request = workload.request;
        const std::string& label = workload.label;
        if (!methods.empty()) request.optimizer = methods[0].apply(request.optimizer);
        const ThreadPool pool(hardware_threads());
        RunControl callbacks;
        callbacks.runner = &pool;
        std::fprintf(stderr, "Table I on %s: %d seed(s), method %s, engine %s, %d thread(s)\n",
                     label.c_str(), seeds, request.optimizer.method.c_str(), request.engine.c_str(),
                     pool.concurrency());
        if (!as_json)
          std::printf("%4s %6s %6s %-12s %12s %12s %9s %9s %9s %10s\n", "num", "degree", "steps",
                      "method", "initial_G", "G_after", "init_G/S", "G/S", "evals", "time_ms");
        api::json rows = api::json::array();
        int num = 0;
        for (const auto& [degree, steps] : cells) {
          const Row row = run_cell(workload.scene, request, degree, steps, seeds, callbacks);
          ++num;
          if (as_json) {
            rows.push_back({{"degree", row.degree},
                            {"steps", row.steps},
                            {"method", row.method},
                            {"initial_cost", row.initial_cost},
                            {"cost", row.cost},
                            {"initial_cost_per_step", row.initial_cost / row.steps},
                            {"cost_per_step", row.cost / row.steps},
                            {"evaluations", row.evaluations},
                            {"time_ms", row.time_ms}});
            std::fprintf(stderr, "  row %d/%zu done\n", num, cells.size());
          } else {
            std::printf("%4d %6d %6d %-12s %12.3f %12.3f %9.3f %9.3f %9.0f %10.0f\n", num,
                        row.degree, row.steps, row.method.c_str(), row.initial_cost, row.cost,
                        row.initial_cost / row.steps, row.cost / row.steps, row.evaluations,
                        row.time_ms);
            std::fflush(stdout);
          }
        }
        if (as_json) std::cout << rows.dump(1) << "\n";
        return 0;
      });
}

}  // namespace

int run_bench(Arguments& args) {
  const auto& words = args.positional();
  if (!words.empty() && words[0] == "table1") return table1(args);
  if (!words.empty() && words[0] == "pd") return bench_pd(args);
  if (!words.empty() && words[0] == "evaluate") return bench_evaluate(args);
  if (!words.empty() && words[0] == "replan") return bench_replan(args);
  if (!words.empty() && words[0] == "optimum") return bench_optimum(args);
  if (!words.empty() && words[0] == "ingest") return bench_ingest(args);
  if (!words.empty() && words[0] == "ports") return bench_ports(args);
  if (!words.empty() && words[0] == "fidelity") return bench_fidelity(args);
  std::fprintf(stderr,
               "usage: mirsplan bench table1 [--scene S.json --request R.json] "
               "[--seeds N] [--cells DxS,...] [--method M | --compare A,B,...] [--json]\n"
               "       mirsplan bench optimum [--scene S.json --request R.json] [--cells DxS,...] "
               "[--seeds N] [--methods A,B,...]\n"
               "       mirsplan bench pd [--scene S.json --request R.json] "
               "[--trajectories N] [--repeats K] [--json]\n"
               "       mirsplan bench evaluate [--scene S.json --request R.json] "
               "[--poses N] [--repeats K] [--json]\n"
               "       mirsplan bench replan [--scene S.json --request R.json] [--seeds N] "
               "[--moves M] [--json]\n"
               "       mirsplan bench ingest [--scene S.json | --points P] [--repeats K] "
               "[--json]\n"
               "       mirsplan bench fidelity --manifest M.json --scene S.json --requests "
               "A.json,B.json [--paths N] [--seed K] [--json]\n"
               "       mirsplan bench ports [--anatomy DIR] [--near x,y,z] [--radius R] "
               "[--spacing S] [--max-evaluations N] [--png-dir D] [--json]\n");
  return 2;
}

}  // namespace mirsplan::cli

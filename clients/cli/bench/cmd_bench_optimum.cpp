// mirsplan bench optimum: an exhaustive search for each Table I cell's
// best-known G (many seeds, large budgets, several methods), kept in
// tests/bench/optima/<workload>.json with the control points that reach it.
// It is bench table1 --compare with settings no plan would use.
#include <chrono>
#include <cstdio>
#include <exception>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/bench_workloads.h"
#include "clients/cli/bench/method_spec.h"
#include "clients/cli/bench/optima.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

constexpr const char* kExhaustiveMethods = "DEFAULT/max_evaluations=40000/restarts=40";
constexpr int kExhaustiveSeeds = 40;

}  // namespace

int bench_optimum(Arguments& args) {
  std::optional<WorkloadFiles> files;
  std::vector<MethodSpec> methods;
  std::vector<Cell> cells;
  int seeds = kExhaustiveSeeds;
  return run_command(
      "bench optimum",
      [&] {
        files = workload_files(args);
        seeds = static_cast<int>(args.integer("seeds", kExhaustiveSeeds, 1, 100000));
        methods = parse_method_list(args.value("methods").value_or(kExhaustiveMethods));
        cells = parse_cells(args.value("cells").value_or(""));
        args.finish();
      },
      [&]() -> int {
        const Workload workload = workload_or_example(files);
        Optima optima = load_optima(workload, optima_dir());
        const auto started = std::chrono::steady_clock::now();
        const int status = compare_methods(workload, methods, cells, seeds, false, optima);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::string methods_text;
        for (const MethodSpec& m : methods)
          methods_text += (methods_text.empty() ? "" : ",") + m.label;
        char line[160];
        std::snprintf(line, sizeof line, "%zu cell(s), seeds 1..%d, %.0f s: ", cells.size(), seeds,
                      seconds);
        optima.searches.push_back(line + methods_text);
        save_optima(optima);
        std::printf("bench optimum: %s\nwrote %s\n", optima.searches.back().c_str(),
                    optima.path.c_str());
        return status;
      });
}

}  // namespace mirsplan::cli

// The benchmarks' commands, one file each, dispatched by run_bench
// (cmd_bench.cpp); they share the everyday commands' argument parser.
#pragma once

#include <utility>
#include <vector>

#include "clients/cli/commands.h"

namespace mirsplan::cli {

// mirsplan bench pd (cmd_bench_pd.cpp), dispatched by run_bench.
int bench_pd(Arguments& args);
// mirsplan bench evaluate (cmd_bench_evaluate.cpp): `mirsplan evaluate` end to end against bench
// pd's baseline.
int bench_evaluate(Arguments& args);
// mirsplan bench replan (cmd_bench_replan.cpp): warm re-planning after a 5 mm goal move.
int bench_replan(Arguments& args);
// mirsplan bench ingest (cmd_bench_ingest.cpp): parse, hulls, broad phase and stored text of a
// large scene, the old way and the new way.
int bench_ingest(Arguments& args);
// mirsplan bench fidelity (cmd_bench_fidelity.cpp): model against true surfaces, plans and random
// paths.
int bench_fidelity(Arguments& args);
// mirsplan bench ports (cmd_bench_ports.cpp): the port search on a real abdomen.
int bench_ports(Arguments& args);
struct Workload;
struct MethodSpec;
struct Optima;
// mirsplan bench table1 --compare A,B,... (cmd_bench_compare.cpp): Table I for
// several methods side by side, with the spread over the seeds and the gap
// to the best-known G, which it updates when a run beats it.
int compare_methods(const Workload& workload, const std::vector<MethodSpec>& methods,
                    const std::vector<std::pair<int, int>>& cells, int seeds, bool as_json,
                    Optima& optima);
// mirsplan bench optimum (cmd_bench_optimum.cpp): the exhaustive search that
// records the best-known G of each cell.
int bench_optimum(Arguments& args);

}  // namespace mirsplan::cli

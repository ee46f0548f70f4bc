# The benchmarks behind `mirsplan bench ...` (table1, optimum, pd, evaluate,
# replan, ingest, ports), kept out of the core and out of the everyday
# commands; nothing here is installed.

# bench pd, bench evaluate and tests/bench/pd_benchmark.cpp measure the
# engines against what a first user of libccd writes (pd_baseline.h).
add_library(mirsplan_pd_baseline STATIC pd_baseline.cpp)
target_include_directories(mirsplan_pd_baseline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_pd_baseline PUBLIC mirsplan::core PRIVATE ccd)

# The commands, with their workloads, method specs, best-known optima,
# statistics and PNG maps; run_bench (bench.h) is their one entry.
add_library(mirsplan_bench STATIC
  bench_workloads.cpp
  cmd_bench.cpp
  cmd_bench_compare.cpp
  cmd_bench_evaluate.cpp
  cmd_bench_fidelity.cpp
  cmd_bench_ingest.cpp
  cmd_bench_optimum.cpp
  cmd_bench_pd.cpp
  cmd_bench_ports.cpp
  cmd_bench_replan.cpp
  method_spec.cpp
  optima.cpp
  png.cpp)
target_link_libraries(mirsplan_bench PUBLIC mirsplan_cli_common PRIVATE mirsplan_pd_baseline ZLIB::ZLIB)

# The mirsplan command: plan, evaluate, scene-gen and the benchmarks, on the
# same api documents as the server, without the server.
add_executable(mirsplan
  arguments.cpp
  bench_workloads.cpp
  cmd_bench.cpp
  cmd_bench_compare.cpp
  cmd_bench_evaluate.cpp
  cmd_bench_ingest.cpp
  cmd_bench_optimum.cpp
  cmd_bench_pd.cpp
  cmd_bench_ports.cpp
  cmd_bench_replan.cpp
  cmd_evaluate.cpp
  cmd_export.cpp
  cmd_plan.cpp
  cmd_ports.cpp
  cmd_scene_gen.cpp
  cmd_scene_import.cpp
  files.cpp
  inputs.cpp
  interrupt.cpp
  main.cpp
  method_spec.cpp
  optima.cpp
  png.cpp
  run_command.cpp
  summary.cpp
  surface_file.cpp)
# Its own headers are included as "clients/cli/...".
target_include_directories(mirsplan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan PRIVATE mirsplan::api mirsplan::core mirsplan::import mirsplan::synthetic
                      mirsplan::thread_pool mirsplan_pd_baseline ZLIB::ZLIB)

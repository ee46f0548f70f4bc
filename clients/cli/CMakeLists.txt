# The mirsplan command: plan, evaluate, ports, scene-gen and scene-import on
# the same api documents as the server, without the server; `mirsplan bench`
# is handed to the benchmarks in bench/, built apart (mirsplan_bench).

# What every command shares, the benchmarks' too: the argument parser and
# run_command, reading the scene and request documents, writing files, and
# reading a surface mesh.
add_library(mirsplan_cli_common STATIC
  arguments.cpp
  files.cpp
  inputs.cpp
  plan_inputs.cpp
  run_command.cpp
  surface_file.cpp)
# The CLI's own headers are included as "clients/cli/...".
target_include_directories(mirsplan_cli_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_cli_common PUBLIC mirsplan::api mirsplan::core mirsplan::import
                      mirsplan::synthetic mirsplan::thread_pool)

add_subdirectory(bench)

add_executable(mirsplan
  cmd_evaluate.cpp
  cmd_export.cpp
  cmd_fidelity.cpp
  cmd_plan.cpp
  cmd_ports.cpp
  cmd_scene_gen.cpp
  cmd_scene_import.cpp
  interrupt.cpp
  main.cpp
  summary.cpp)
target_link_libraries(mirsplan PRIVATE mirsplan_cli_common mirsplan_bench)

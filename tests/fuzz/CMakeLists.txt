# libFuzzer harnesses (MIRSPLAN_FUZZ=ON, clang): one executable a parser, each
# named fuzz_<name> after its source. tests/fuzz/run.sh builds and runs them.
function(mirsplan_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  # The private api headers (json_reader.h and the like) are not used: the
  # harnesses go through the public interfaces only, as a client would.
endfunction()

mirsplan_fuzzer(scene mirsplan::api)
mirsplan_fuzzer(plan_request mirsplan::api)
mirsplan_fuzzer(evaluate_request mirsplan::api)
mirsplan_fuzzer(import_manifest mirsplan::api mirsplan::import)
mirsplan_fuzzer(mesh mirsplan::import)
mirsplan_fuzzer(nifti mirsplan::import)
if(TARGET mirsplan_server)
  # The harness silences the server's log (spdlog) and drives httplib itself.
  find_package(spdlog REQUIRED)
  mirsplan_fuzzer(http mirsplan_server spdlog::spdlog)
endif()

add_custom_target(fuzzers)
add_dependencies(fuzzers fuzz_scene fuzz_plan_request fuzz_evaluate_request fuzz_import_manifest
                 fuzz_mesh fuzz_nifti)
if(TARGET mirsplan_server)
  add_dependencies(fuzzers fuzz_http)
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read the real abdomen from ../shared beside the checkout (CI lays it
# there); MIRSPLAN_SHARED_DIR in the environment overrides the location.
set(MIRSPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")

add_library(mirsplan_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
target_include_directories(mirsplan_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_test_support PUBLIC mirsplan_api mirsplan_core Qhull::qhull_r GTest::gtest)
target_compile_definitions(mirsplan_test_support PRIVATE
  MIRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MIRSPLAN_DEFAULT_SHARED_DIR="${MIRSPLAN_SHARED_DIR}"
  MIRSPLAN_CLI_PATH="$<TARGET_FILE:mirsplan>")

foreach(layer core api cli server)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_executable(${layer}_tests ${sources})
    target_link_libraries(${layer}_tests PRIVATE mirsplan_test_support GTest::gtest_main Threads::Threads)
    gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
if(TARGET cli_tests)
  add_dependencies(cli_tests mirsplan)
endif()
if(TARGET server_tests)
  target_link_libraries(server_tests PRIVATE mirsplan_server)
endif()

# The HTTP service end to end: the real mirsplan-server on a free loopback
# port, driven by Debian's python3 (stdlib + jsonschema + yaml) and checked
# against api/openapi.yaml.
if(TARGET mirsplan-server)
  add_test(NAME http_integration
           COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/integration -v)
  set_tests_properties(http_integration PROPERTIES
    TIMEOUT 900
    ENVIRONMENT "MIRSPLAN_SERVER=$<TARGET_FILE:mirsplan-server>;MIRSPLAN_SHARED_DIR=${MIRSPLAN_SHARED_DIR}")
endif()

# The penetration-depth benchmark (Google Benchmark): a benchmark, not a test,
# so not registered with CTest. Run build/tests/pd_benchmark.
find_package(benchmark REQUIRED)
add_executable(pd_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/bench/pd_benchmark.cpp)
target_link_libraries(pd_benchmark PRIVATE mirsplan_pd_baseline mirsplan_core ccd benchmark::benchmark)

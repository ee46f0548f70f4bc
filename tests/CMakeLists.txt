find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read the real abdomen from ../shared beside the checkout (CI lays it
# there); MIRSPLAN_SHARED_DIR in the environment overrides the location.
set(MIRSPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")

add_library(mirsplan_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/support/nifti_fixture.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/support/mesh_fixture.cpp)
# The NIfTI fixture writer uses nifti1.h's header layout and zlib.
target_include_directories(mirsplan_test_support PUBLIC ${NIFTI_INCLUDE_DIR})
target_include_directories(mirsplan_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_test_support PUBLIC mirsplan::api mirsplan::core mirsplan::synthetic ZLIB::ZLIB
                      GTest::gtest)
target_compile_definitions(mirsplan_test_support PRIVATE
  MIRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MIRSPLAN_DEFAULT_SHARED_DIR="${MIRSPLAN_SHARED_DIR}"
  MIRSPLAN_CLI_PATH="$<TARGET_FILE:mirsplan>")

# One executable a layer, from every test_*.cpp in the layer's folder: the
# tests mirror the source tree (tests/core/geometry/ tests core/geometry/,
# tests/server/http/ tests server/http/, tests/clients/cli/ the CLI). A
# layer's unit tests may include its private headers (core:
# "narrow_phase/gjk.h"; api: "json/json_reader.h"); nothing else may.
function(mirsplan_layer_tests name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE mirsplan_test_support GTest::gtest_main Threads::Threads)
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mirsplan_layer_tests(core core)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(core_tests PRIVATE mirsplan::thread_pool mirsplan::import mirsplan::tissue)
# The NIfTI tests write their fixtures with nifticlib's header structs and zlib.
target_include_directories(core_tests PRIVATE ${NIFTI_INCLUDE_DIR})
target_link_libraries(core_tests PRIVATE ZLIB::ZLIB)

mirsplan_layer_tests(api api)
target_include_directories(api_tests PRIVATE ${PROJECT_SOURCE_DIR}/api)

mirsplan_layer_tests(cli clients/cli)
add_dependencies(cli_tests mirsplan)

mirsplan_layer_tests(server server)
target_link_libraries(server_tests PRIVATE mirsplan_server ZLIB::ZLIB)

# Under TSan (tests/sanitizers.sh) only the tests that run work on several
# threads are built, core's and the server's in one executable: the other
# test files would cost build time and run on one thread.
if(MIRSPLAN_SANITIZE STREQUAL "thread")
  add_executable(thread_tests
    core/planner/test_cost_planner.cpp core/optimizers/test_multistart.cpp
    core/optimizers/test_nlopt_optimizer.cpp core/engines/test_penetration_warm.cpp
    core/planner/test_warm_start.cpp core/thread_pool/test_thread_pool.cpp
    server/http/test_connections.cpp server/jobs/test_job_service.cpp
    server/scenes/test_scene_registry.cpp)
  target_include_directories(thread_tests PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(thread_tests PRIVATE mirsplan_test_support mirsplan::thread_pool
                        mirsplan_server GTest::gtest_main Threads::Threads)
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
  if(MIRSPLAN_BUILD_WEB)
    # test_web checks that the server serves the UI built beside it.
    set_property(TEST http_integration APPEND PROPERTY ENVIRONMENT "MIRSPLAN_WEB_DIST=${MIRSPLAN_WEB_DIST}")
    # The web UI: its pure code under vitest, then the browser tests
    # (Playwright driving Debian's chromium) against the real server serving
    # the built UI. Both use the packages the build's `npm ci` installed.
    add_test(NAME web_unit COMMAND ${MIRSPLAN_NPM} test --silent
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/clients/web)
    add_test(NAME web_browser
             COMMAND bash ${PROJECT_SOURCE_DIR}/clients/web/e2e/run.sh $<TARGET_FILE:mirsplan-server>
                     ${MIRSPLAN_WEB_DIST})
    set_tests_properties(web_unit PROPERTIES TIMEOUT 300)
    # The browser tests start plans of their own: alone, so that they do not
    # share the 2 cores with the other plan-heavy tests.
    set_tests_properties(web_browser PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                         ENVIRONMENT "MIRSPLAN_SHARED_DIR=${MIRSPLAN_SHARED_DIR}")
  endif()
  # Pooled clients (Node's fetch and http.Agent, Python's http.client) reusing
  # their kept connections after idle pauses of 0-70 s (issue 26): about 100 s,
  # nearly all of it idle, so it does not need the machine to itself.
  add_test(NAME http_pooled_clients
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/pooled_clients.py)
  set_tests_properties(http_pooled_clients PROPERTIES TIMEOUT 600
                       ENVIRONMENT "MIRSPLAN_SERVER=$<TARGET_FILE:mirsplan-server>")
  # The Python client as pip installs it into a fresh venv, its suite run
  # against the installed package.
  add_test(NAME python_client_installed
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/python_client_installed.sh)
  set_tests_properties(python_client_installed PROPERTIES TIMEOUT 600
                       ENVIRONMENT "MIRSPLAN_SERVER=$<TARGET_FILE:mirsplan-server>")
  # The soak's short form (tests/soak/soak.py; docs/operations.md has the 20-minute
  # run): two minutes of mixed load on one server with --workers 2, every
  # answer, stream, log line and resource sample checked. Alone, so that its
  # latency figures are the server's and not the other tests'.
  add_test(NAME soak COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.py --duration 120 --seed 1)
  set_tests_properties(soak PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE
                       ENVIRONMENT "MIRSPLAN_SERVER=$<TARGET_FILE:mirsplan-server>")
endif()

# PostgreSQL: each test starts a throwaway PostgreSQL 15 cluster of its own
# (tests/integration/pg_cluster.py: initdb and pg_ctl as an unprivileged
# user, a free loopback port) and removes it at the end.
set(MIRSPLAN_PG_CLUSTER /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/pg_cluster.py --)
# The Store contract (tests/server/store/test_store.cpp) on PostgreSQL.
add_test(NAME store_postgres
         COMMAND ${MIRSPLAN_PG_CLUSTER} $<TARGET_FILE:server_tests> --gtest_filter=Postgres/*)
set_tests_properties(store_postgres PROPERTIES TIMEOUT 300)
if(TARGET mirsplan-server)
  # The whole HTTP integration suite again, every server on PostgreSQL.
  add_test(NAME http_integration_postgres
           COMMAND ${MIRSPLAN_PG_CLUSTER} /usr/bin/python3 -m unittest discover
                   -s ${CMAKE_CURRENT_SOURCE_DIR}/integration -v)
  get_test_property(http_integration ENVIRONMENT MIRSPLAN_HTTP_ENV)
  set_tests_properties(http_integration_postgres PROPERTIES TIMEOUT 900
                       ENVIRONMENT "${MIRSPLAN_HTTP_ENV}")
  # Three replicas, kill -9, SIGSTOP past the lease, PostgreSQL stopped for
  # 10 s, streams and cancels across replicas (each class its own cluster).
  add_test(NAME replicas
           COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/replicas -v)
  # Alone: its checks of "within the lease" and "within a second" should not
  # share the 2 cores with the other plan-heavy tests.
  set_tests_properties(replicas PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                       ENVIRONMENT "MIRSPLAN_SERVER=$<TARGET_FILE:mirsplan-server>;MIRSPLAN_SHARED_DIR=${MIRSPLAN_SHARED_DIR}")
endif()

# The penetration-depth benchmark (Google Benchmark): a benchmark, not a test,
# so not registered with CTest. Run build/tests/pd_benchmark.
find_package(benchmark REQUIRED)
add_executable(pd_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/bench/pd_benchmark.cpp)
target_link_libraries(pd_benchmark PRIVATE mirsplan_pd_baseline mirsplan::synthetic benchmark::benchmark)

# The installed package as another project uses it: the README's C++ example
# built against a temporary prefix, its cost checked against the CLI's.
add_test(NAME consumer_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:mirsplan>)
set_tests_properties(consumer_package PROPERTIES TIMEOUT 600)

# The HuBMAP meshes imported with the shipped manifest, and the
# cholecystectomy planned on them (clients/examples/import-hubmap.sh).
add_test(NAME import_hubmap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/import_hubmap.sh $<TARGET_FILE:mirsplan>)
set_tests_properties(import_hubmap PROPERTIES TIMEOUT 600
                     ENVIRONMENT "MIRSPLAN_SHARED_DIR=${MIRSPLAN_SHARED_DIR}")

# The layers point one way and the core's private headers stay private.
add_test(NAME layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)

# Every C++ file follows .clang-format.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)

# The README and docs/ stay true (tests/docs/check_readme.py): every code block
# of the README marked with how it is kept true, the file blocks equal to the
# files their tests run, every link and #anchor of the README and docs/
# resolving, and docs/routes.md what api/openapi.yaml gives.
add_test(NAME docs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py)
if(TARGET mirsplan-server)
  # The README's examples run in order against this build, in a scratch copy of
  # the checkout, the server on a free port (about 20 s).
  add_test(NAME readme_commands
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py --build ${PROJECT_BINARY_DIR})
  set_tests_properties(readme_commands PROPERTIES TIMEOUT 600)
endif()

# No function in the core, the api or the server runs over 80 lines.
add_test(NAME function_length
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py
                 --dirs core api server)

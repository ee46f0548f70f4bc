# mirsplan-server: the HTTP/JSON planning service (cpp-httplib, spdlog, SQLite or PostgreSQL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PostgreSQL REQUIRED)  # libpq (Debian's libpq-dev)
find_package(OpenSSL REQUIRED)     # libcrypto: SHA-256 of tokens for the logs (libssl-dev)

# The OpenAPI document is served at /openapi.yaml; embed it so the binary
# needs no file beside it.
set(OPENAPI_FILE ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OPENAPI_FILE})
if(EXISTS ${OPENAPI_FILE})
  file(READ ${OPENAPI_FILE} OPENAPI_TEXT)
else()
  set(OPENAPI_TEXT "")
endif()
set(OPENAPI_CPP ${CMAKE_CURRENT_BINARY_DIR}/openapi_text.cpp)
file(CONFIGURE OUTPUT ${OPENAPI_CPP} CONTENT
  "// Generated from api/openapi.yaml.\n#include \"server/http/openapi_text.h\"\nnamespace mirsplan::server {\nconst char* openapi_text() {\n  return R\"MIRSPLAN_OPENAPI(@OPENAPI_TEXT@)MIRSPLAN_OPENAPI\";\n}\n}  // namespace mirsplan::server\n"
  @ONLY)

add_library(mirsplan_server STATIC
  # http/: the HTTP transport: listening, connections, compression, tokens, the UI's files
  http/auth.cpp
  http/compression.cpp
  http/connections.cpp
  http/header_text.cpp
  http/http_server.cpp
  http/http_support.cpp
  http/lingering_close.cpp
  http/socket_lookup.cpp
  http/web_assets.cpp
  # routes/: what each route does, in terms of the api's documents
  routes/routes_export.cpp
  routes/routes_fidelity.cpp
  routes/routes_operations.cpp
  routes/routes_jobs.cpp
  routes/routes_scene_import.cpp
  routes/routes_scenes.cpp
  routes/routes_web.cpp
  # jobs/: the job service: the queue, workers and the two kinds of job
  jobs/job_service.cpp
  jobs/job_worker.cpp
  jobs/port_search_job.cpp
  jobs/worker_priority.cpp
  # store/: where scenes and jobs are kept: SQLite or PostgreSQL, and change notices
  store/change_feed.cpp
  store/ids.cpp
  store/pg_connection.cpp
  store/postgres_store.cpp
  store/sqlite_store.cpp
  store/stored_names.cpp
  # scenes/: built scenes: the cache and the size limits
  scenes/scene_limits.cpp
  scenes/scene_registry.cpp
  # process/: the process: flags, logging, metrics, memory, clocks
  process/clock.cpp
  process/config.cpp
  process/heap.cpp
  process/latency.cpp
  process/log.cpp
  process/machine_memory.cpp
  process/metrics.cpp
  ${OPENAPI_CPP})
# The server's own headers are included as "server/..." (the tests use them too).
target_include_directories(mirsplan_server PUBLIC ${PROJECT_SOURCE_DIR})
# httplib, the api and the thread pool are in its headers; logging and storage are not.
target_link_libraries(mirsplan_server PUBLIC mirsplan::api mirsplan::core mirsplan::thread_pool
                      PkgConfig::HTTPLIB Threads::Threads PostgreSQL::PostgreSQL PRIVATE spdlog::spdlog SQLite::SQLite3 ZLIB::ZLIB OpenSSL::Crypto)

# Where a server run from the build tree finds the UI (clients/web builds it
# there); an installed server looks in share/mirsplan/web first.
target_compile_definitions(mirsplan_server PRIVATE
  MIRSPLAN_BUILD_WEB_ROOT="${PROJECT_BINARY_DIR}/clients/web/dist")

add_executable(mirsplan-server main.cpp)
target_link_libraries(mirsplan-server PRIVATE mirsplan_server)

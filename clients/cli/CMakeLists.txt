file(GLOB MIRSPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The penetration-depth benchmark's workload and plain-libccd baseline: shared
# by `mirsplan bench pd` and tests/bench/pd_benchmark.cpp.
list(FILTER MIRSPLAN_CLI_SOURCES EXCLUDE REGEX "/pd_baseline\\.cpp$")
add_library(mirsplan_pd_baseline STATIC ${CMAKE_CURRENT_SOURCE_DIR}/pd_baseline.cpp)
target_link_libraries(mirsplan_pd_baseline PUBLIC mirsplan_core PRIVATE ccd)

add_executable(mirsplan ${MIRSPLAN_CLI_SOURCES})
target_link_libraries(mirsplan PRIVATE mirsplan_server mirsplan_api mirsplan_core mirsplan_pd_baseline ccd)

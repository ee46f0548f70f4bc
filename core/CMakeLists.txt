# The planning library: scene, probe, penetration depth, trajectory, cost, optimisers.
# No JSON, no HTTP, no logging: value types in, value types out.
file(GLOB MIRSPLAN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mirsplan_core STATIC ${MIRSPLAN_CORE_SOURCES})
target_include_directories(mirsplan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_core PUBLIC Eigen3::Eigen PRIVATE ccd Qhull::qhull_r NLopt::nlopt)

file(GLOB MIRSPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mirsplan ${MIRSPLAN_CLI_SOURCES})
target_link_libraries(mirsplan PRIVATE mirsplan_api mirsplan_core)

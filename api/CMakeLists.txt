# The wire format: JSON documents <-> core types, validation with JSON pointers.
file(GLOB MIRSPLAN_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mirsplan_api STATIC ${MIRSPLAN_API_SOURCES})
target_include_directories(mirsplan_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mirsplan_api PUBLIC mirsplan_core nlohmann_json::nlohmann_json)

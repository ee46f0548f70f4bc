# The wire format: JSON documents <-> core types, validation with JSON pointers.
# Public headers: include/mirsplan/api/ (installed; <mirsplan/api/...>); the
# readers, writers and pointer helpers beside this file are private.
add_library(mirsplan_api
  duplicate_keys.cpp
  error_list.cpp
  errors.cpp
  evaluate_document.cpp
  export_csv.cpp
  export_slicer.cpp
  export_stl.cpp
  import_manifest.cpp
  json_failure_pointer.cpp
  json_pointer.cpp
  json_reader.cpp
  json_text.cpp
  json_text_writer.cpp
  json_writer.cpp
  message_text.cpp
  organ_presets.cpp
  patient_frame.cpp
  plan_document.cpp
  plan_export.cpp
  plan_settings.cpp
  port_search_document.cpp
  probe_document.cpp
  resources.cpp
  result_document.cpp
  scene_import.cpp
  scene_document.cpp
  scene_coordinate_system.cpp
  scene_geometry.cpp
  scene_text_reader.cpp
  scene_text_writer.cpp
  totalsegmentator_labels.cpp)
add_library(mirsplan::api ALIAS mirsplan_api)
set_target_properties(mirsplan_api PROPERTIES EXPORT_NAME api)
target_include_directories(mirsplan_api
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# documents.h takes and returns nlohmann::json: a public dependency.
target_link_libraries(mirsplan_api PUBLIC mirsplan_core nlohmann_json::nlohmann_json PRIVATE mirsplan_import)

# The wire format: JSON documents <-> core types, validation with JSON pointers.
# Public headers: include/mirsplan/api/ (installed; <mirsplan/api/...>); the
# folders json/, documents/, import/ and export/ are private, included by folder
# ("json/json_reader.h"; docs/layout.md).
add_library(mirsplan_api
  # json/: reading and writing JSON: pointers, readers, writers, error lists
  json/duplicate_keys.cpp
  json/error_list.cpp
  json/errors.cpp
  json/json_failure_pointer.cpp
  json/json_pointer.cpp
  json/json_reader.cpp
  json/json_text.cpp
  json/json_text_writer.cpp
  json/json_writer.cpp
  json/message_text.cpp
  # documents/: the wire documents: scenes, plan and port search requests, results, resources
  documents/evaluate_document.cpp
  documents/fidelity_document.cpp
  documents/plan_document.cpp
  documents/plan_settings.cpp
  documents/port_search_document.cpp
  documents/probe_document.cpp
  documents/resources.cpp
  documents/result_document.cpp
  documents/scene_coordinate_system.cpp
  documents/scene_document.cpp
  documents/scene_geometry.cpp
  documents/scene_text_reader.cpp
  documents/scene_text_writer.cpp
  documents/source_surfaces.cpp
  # import/: the anatomy import: manifests, patient frames, label names, organ presets
  import/import_manifest.cpp
  import/organ_presets.cpp
  import/patient_frame.cpp
  import/scene_import.cpp
  import/totalsegmentator_labels.cpp
  # export/: a finished plan as files for other tools: Slicer markups, STL, CSV
  export/export_csv.cpp
  export/export_slicer.cpp
  export/export_stl.cpp
  export/plan_export.cpp)
add_library(mirsplan::api ALIAS mirsplan_api)
set_target_properties(mirsplan_api PROPERTIES EXPORT_NAME api)
target_include_directories(mirsplan_api
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# documents.h takes and returns nlohmann::json: a public dependency.
target_link_libraries(mirsplan_api PUBLIC mirsplan_core nlohmann_json::nlohmann_json PRIVATE mirsplan_import)

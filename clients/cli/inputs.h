// Loading the scene and request documents that the commands share.
#pragma once

#include <string>

#include <mirsplan/api/documents.h>
#include <mirsplan/planner.h>
#include <mirsplan/scene.h>

namespace mirsplan::cli {

// Raised after the errors have been reported on stderr; the command exits 2.
struct InputError {};

// Parses, validates and builds the scene document at `path`.
Scene load_scene(const std::string& path);
// Parses the JSON document at `path` (syntax only).
api::json load_document(const std::string& path, const std::string& what);

// Runs `parse` on the document; ValidationError is reported (naming `what`)
// and becomes InputError.
template <class Parse>
auto validated(const std::string& what, Parse parse) -> decltype(parse());

void report(const std::string& what, const api::ValidationError& e);

// A scene with a plan request, as the bench commands run them.
struct Workload {
  std::string label;
  std::string key;  // names its files: "example", or "<scene name>--<request file stem>"
  SceneSpec spec;   // the points as given (the plain-libccd baseline needs them raw)
  Scene scene;
  PlanRequest request;
};
// The shipped example, which is exactly scene-gen's default output.
Workload example_workload();
// A scene file with a plan request file, validated (InputError on failure).
Workload load_workload(const std::string& scene_path, const std::string& request_path);

template <class Parse>
auto validated(const std::string& what, Parse parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const api::ValidationError& e) {
    report(what, e);
    throw InputError{};
  }
}

}  // namespace mirsplan::cli

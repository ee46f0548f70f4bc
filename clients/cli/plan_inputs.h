// Inputs that several commands read the same way: the files an import
// manifest names (scene-import, fidelity) and a finished plan as a file
// (export, fidelity).
#pragma once

#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/scene_import.h>

namespace mirsplan::cli {

// The manifest at `path`, validated (InputError after reporting).
api::ImportManifest load_manifest(const std::string& path);
// The files the manifest names, read from beside it (the manifest at
// `manifest_path`); a missing one is an error at the field that names it.
api::ImportFiles read_manifest_files(const api::ImportManifest& manifest,
                                     const std::string& manifest_path);

// The organs' true surfaces the manifest at `path` names (api::import_sources).
std::vector<api::SourceSurface> load_sources(const std::string& manifest_path);

struct PlanFiles {
  std::string name;  // the plan id, or the result file's stem
  api::json request, result;
  std::string pointer;  // of the result in its file
};
// --result is `mirsplan plan`'s result, with --request the plan request it
// ran; or a plan as GET /v1/plans/{id} gives it, which holds both. A plan
// without a result, or a result without its request, is refused in the
// words of `command` ("export": "nothing to export").
PlanFiles read_plan_files(const std::string& command, const std::string& result_path,
                          const std::string& request_path);

}  // namespace mirsplan::cli

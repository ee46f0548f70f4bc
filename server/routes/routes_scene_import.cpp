// POST /v1/scenes:import: a manifest and the files it names, uploaded as
// multipart/form-data, become a stored scene (the same api code as
// `mirsplan scene-import`); the answer is POST /v1/scenes's plus the report.
#include <cstdlib>
#include <map>

#include <mirsplan/api/fidelity.h>
#include <mirsplan/api/resources.h>
#include <mirsplan/api/scene_import.h>

#include "server/http/http_support.h"
#include "server/process/clock.h"
#include "server/scenes/scene_limits.h"
#include "server/store/ids.h"

namespace mirsplan::server {
namespace {

constexpr const char* kManifestPart = "manifest";

// Pointers are into the manifest; a problem with the upload's parts
// themselves is at pointer "" and named in the message.
api::ValidationError upload_error(const std::string& message) {
  return api::ValidationError(std::vector<api::FieldError>{{"", message}});
}

struct Upload {
  api::ImportManifest manifest;
  api::ImportFiles files;
};

// The manifest part (parsed) and the file parts by file name. A file the
// manifest names twice in the upload is reported at its pointer, once the
// manifest is known.
Upload read_upload(const httplib::Request& req) {
  const auto manifests = req.files.equal_range(kManifestPart);
  if (manifests.first == manifests.second)
    throw upload_error(
        "the upload has no part named \"manifest\" (the import manifest, JSON text)");
  if (std::next(manifests.first) != manifests.second)
    throw upload_error("the upload has more than one part named \"manifest\"");
  api::json doc;
  try {
    doc = api::parse_json_text(manifests.first->second.content);
  } catch (const api::ValidationError& e) {
    // 422, not 400: the body (multipart) parsed; one part's content is bad.
    std::vector<api::FieldError> errors = e.errors();
    for (api::FieldError& error : errors)
      if (error.pointer.empty()) error.message = "the manifest part is not JSON: " + error.message;
    throw api::ValidationError(errors);
  }
  Upload upload;
  upload.manifest = api::parse_import_manifest(doc);
  std::map<std::string, std::string> pointers;  // path -> the manifest pointer naming it
  for (const api::ManifestFile& f : api::manifest_files(upload.manifest))
    pointers[f.path] = f.pointer;
  std::vector<api::FieldError> errors;
  for (const auto& [name, part] : req.files) {
    if (name == kManifestPart) continue;
    if (part.filename.empty()) {
      errors.push_back({"", "the part named \"" + name +
                                "\" has no filename; each file part's filename is the path the "
                                "manifest names"});
      continue;
    }
    if (!upload.files.emplace(part.filename, part.content).second) {
      const auto named = pointers.find(part.filename);
      errors.push_back({named == pointers.end() ? "" : named->second,
                        part.filename + ": the upload has more than one part with this filename"});
    }
  }
  if (!errors.empty()) throw api::ValidationError(errors);
  return upload;
}

// build_scene's pointers are into the imported scene document, whose objects
// are the manifest's in the same order: point at the object's file instead.
api::ValidationError in_manifest_terms(const api::ValidationError& e,
                                       const api::ImportManifest& manifest) {
  std::vector<api::FieldError> errors;
  for (const api::FieldError& error : e.errors()) {
    std::size_t i = manifest.objects.size();
    if (error.pointer.rfind("/objects/", 0) == 0)
      i = std::strtoul(error.pointer.c_str() + 9, nullptr, 10);
    if (i >= manifest.objects.size()) {
      errors.push_back({"", "the imported scene " + error.pointer + ": " + error.message});
      continue;
    }
    const api::ImportObject& o = manifest.objects[i];
    errors.push_back(
        {"/objects/" + std::to_string(i) + "/" + o.file_field,
         o.file + ": a convex part of the imported object is degenerate (" + error.message + ")"});
  }
  return api::ValidationError(errors);
}

void import_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  if (media_type(req) != "multipart/form-data")
    return send_problem(res, 415, "unsupported-media-type", "Unsupported media type",
                        "the body must be multipart/form-data (a \"manifest\" part and one part "
                        "per file), got '" +
                            req.get_header_value("Content-Type") + "'");
  // The body's size was bounded while it was read (read_body).
  try {
    const Upload upload = read_upload(req);
    const api::ImportManifest& manifest = upload.manifest;
    // One import is one core's work in this request's thread: the plan
    // workers' pool is not shared, so an import never delays a plan's tasks.
    const SerialRunner runner;
    const api::SceneImport imported = api::import_scene(manifest, upload.files, &runner);
    // The manifest's objects, as imported, before their hulls are built.
    check_scene_points(imported.scene, s.config.max_scene_points, "/objects");
    std::shared_ptr<const Scene> scene;
    try {
      scene = std::make_shared<const Scene>(api::build_scene(imported.scene));
    } catch (const api::ValidationError& e) {
      throw in_manifest_terms(e, manifest);
    }
    StoredScene record;
    record.id = random_id("sc_");
    record.summary = api::scene_summary_to_json(record.id, now_rfc3339(), *scene).dump();
    record.document = api::scene_to_json(imported.scene).dump();
    // Kept for the fidelity report and the viewer (routes_fidelity.cpp).
    record.sources = api::source_surfaces_text(imported.sources);
    s.store.put_scene(record);
    s.scenes.add(record.id, std::move(scene));
    // The stored summary is what GET returns; the report is this answer's only.
    std::string body = record.summary;
    body.pop_back();
    body +=
        ",\"import\":" + imported.report.dump(-1, ' ', false, api::json::error_handler_t::replace) +
        "}";
    res.set_header("Location", "/v1/scenes/" + record.id);
    send_json(res, 201, body);
  } catch (const api::ValidationError& e) {
    send_validation_problem(res, e);
  }
}

}  // namespace

std::vector<Route> scene_import_routes(Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  // std::regex: ':' is a literal, and httplib matches whole paths, so neither
  // /v1/scenes nor /v1/scenes/(sc_...) takes this path, nor it theirs.
  return {{"/v1/scenes:import",
           "/v1/scenes:import",
           {{"POST", [&s](R req, W res) { import_scene(s, req, res); }}},
           /*multipart=*/true}};
}

}  // namespace mirsplan::server

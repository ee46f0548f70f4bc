// /v1/scenes: upload (hulls built here, once), list, read, geometry, delete, evaluate.
#include <chrono>
#include <limits>

#include <mirsplan/api/resources.h>

#include "server/http/http_support.h"
#include "server/process/clock.h"
#include "server/process/log.h"
#include "server/scenes/scene_limits.h"
#include "server/store/ids.h"

namespace mirsplan::server {
namespace {

// A valid document is read straight from the text (read_valid_scene_text);
// anything else goes through the JSON tree, which names every error. The
// hulls are built on the plan workers' pool. The log line says where the
// time went.
void create_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  if (!json_body_acceptable(req, res)) return;
  auto start = std::chrono::steady_clock::now();
  std::optional<SceneSpec> spec = api::read_valid_scene_text(req.body);
  std::optional<api::json> doc;
  if (!spec) {
    doc = json_body(req, res);
    if (!doc) return;
  }
  try {
    if (!spec) spec = api::parse_scene(*doc);
    check_scene_points(*spec, s.config.max_scene_points, "/objects");
    const double parse_ms = ms_since(start);
    start = std::chrono::steady_clock::now();
    const TaskRunner* runner = s.jobs.runner();
    auto scene =
        std::make_shared<const Scene>(doc ? api::build_scene(*spec, &*doc, runner)
                                          : api::build_scene_from_text(*spec, req.body, runner));
    const double hulls_ms = ms_since(start);
    start = std::chrono::steady_clock::now();
    StoredScene record;
    record.id = random_id("sc_");
    record.summary = api::scene_summary_to_json(record.id, now_rfc3339(), *scene).dump();
    record.document = api::scene_text(*spec);
    s.store.put_scene(record);
    s.scenes.add(record.id, std::move(scene));
    log_info("scene " + record.id + " created: " + std::to_string(spec->objects.size()) +
             " objects, parse " + ms_text(parse_ms) + ", hulls and broad phase " +
             ms_text(hulls_ms) + ", store " + ms_text(ms_since(start)));
    res.set_header("Location", "/v1/scenes/" + record.id);
    send_json(res, 201, record.summary);
  } catch (const api::ValidationError& e) {
    send_validation_problem(res, e);
  }
}

void list_scenes(Services& s, const httplib::Request& req, httplib::Response& res) {
  const auto limit = integer_parameter(req, res, "limit", 50, 1, 200);
  if (!limit) return;
  const auto before =
      integer_parameter(req, res, "page_token", 0, 1, std::numeric_limits<long>::max());
  if (!before) return;
  api::json items = api::json::array();
  const auto scenes = s.store.list_scenes(*before, static_cast<int>(*limit));
  for (const StoredScene& scene : scenes) items.push_back(api::json::parse(scene.summary));
  const bool more = static_cast<long>(scenes.size()) == *limit;
  send_json(res, 200,
            api::json{{"items", items},
                      {"next_page_token",
                       more ? api::json(std::to_string(scenes.back().seq)) : api::json(nullptr)}});
}

void get_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto scene = s.store.get_scene(id);
  if (!scene) return scene_not_found(res, id);
  if (!req.has_param("include")) return send_json(res, 200, scene->summary);
  if (req.get_param_value("include") != "points")
    return send_problem(res, 400, "bad-request", "Bad query parameter", "include must be 'points'");
  // The stored texts, joined: the summary with the document as one more field.
  std::string body = scene->summary;
  body.pop_back();
  body += ",\"document\":" + scene->document + "}";
  send_json(res, 200, body);
}

// The hulls as meshes for a viewer. Scenes never change, so the ETag is the
// id (and the variant and format version), known before any work: a
// revalidating browser gets its 304 at once.
void get_geometry(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const std::string points = req.has_param("points") ? req.get_param_value("points") : "false";
  if (points != "true" && points != "false")
    return send_problem(res, 400, "bad-request", "Bad query parameter",
                        "points must be 'true' or 'false'");
  const auto scene = s.scenes.get(id);
  if (!scene) return scene_not_found(res, id);
  const std::string etag = "\"" + id + (points == "true" ? "-points" : "") + "-v1\"";
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "private, no-cache");
  if (etag_matches(req, etag)) {
    res.status = 304;
    return;
  }
  std::optional<SceneSpec> spec;
  if (points == "true") {
    const auto stored = s.store.get_scene(id);
    if (!stored) return scene_not_found(res, id);
    spec = api::parse_scene_text(stored->document);
  }
  send_json(res, 200, api::scene_geometry_text(id, *scene, spec ? &*spec : nullptr));
}

void delete_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  if (!s.store.delete_scene(id)) return scene_not_found(res, id);
  s.scenes.remove(id);
  s.jobs.cancel_scene(id);
  res.status = 204;
}

void evaluate_on_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto scene = s.scenes.get(id);
  if (!scene) return scene_not_found(res, id);
  const auto doc = json_body(req, res);
  if (!doc) return;
  try {
    const EvaluateRequest request = api::parse_evaluate_request(*doc, *scene);
    send_json(res, 200,
              api::evaluate_result_text(evaluate(*scene, request), *scene, request.trace));
  } catch (const api::ValidationError& e) {
    send_validation_problem(res, e);
  }
}

}  // namespace

std::vector<Route> scene_routes(Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  return {
      {"/v1/scenes",
       "/v1/scenes",
       {{"POST", [&s](R req, W res) { create_scene(s, req, res); }},
        {"GET", [&s](R req, W res) { list_scenes(s, req, res); }}}},
      {kScenePath,
       "/v1/scenes/{id}",
       {{"GET", [&s](R req, W res) { get_scene(s, req, res); }},
        {"DELETE", [&s](R req, W res) { delete_scene(s, req, res); }}}},
      {std::string(kScenePath) + "/geometry",
       "/v1/scenes/{id}/geometry",
       {{"GET", [&s](R req, W res) { get_geometry(s, req, res); }}}},
      {std::string(kScenePath) + "/evaluate",
       "/v1/scenes/{id}/evaluate",
       {{"POST", [&s](R req, W res) { evaluate_on_scene(s, req, res); }}}},
  };
}

}  // namespace mirsplan::server

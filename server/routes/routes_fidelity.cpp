// How far an imported scene's convex model is from the surfaces it was made
// of (issue 28, item 4; api/fidelity.h): POST /v1/scenes/{id}/fidelity along
// a path or a finished plan, and GET /v1/scenes/{id}/sources, the surfaces
// themselves for a viewer. Both read the sources the import stored with the
// scene (StoredScene::sources); a scene uploaded as hulls has none (409).
#include <chrono>
#include <regex>

#include <mirsplan/api/fidelity.h>
#include <mirsplan/api/resources.h>

#include "server/http/http_support.h"
#include "server/process/log.h"

namespace mirsplan::server {
namespace {

// The scene's stored sources text; nullopt once a 404 or 409 is written.
std::optional<std::string> stored_sources(Services& s, const std::string& id,
                                          httplib::Response& res) {
  auto text = s.store.get_scene_sources(id);
  if (!text) {
    scene_not_found(res, id);
    return std::nullopt;
  }
  if (text->empty()) {
    send_problem(res, 409, "conflict", "Conflict",
                 "scene '" + id +
                     "' was uploaded as hulls (POST /v1/scenes), not imported from meshes or a "
                     "labelmap (POST /v1/scenes:import), so it has no true surface to compare "
                     "its convex model with");
    return std::nullopt;
  }
  return text;
}

api::ValidationError plan_id_error(const std::string& message) {
  return api::ValidationError(std::vector<api::FieldError>{{"/plan_id", message}});
}

// "plan_id" alone names the plan; with path fields beside it the body asks two things.
std::string plan_id_field(const api::json& doc) {
  std::string others;
  for (const auto& [key, value] : doc.items())
    if (key != "plan_id") others += (others.empty() ? "\"" : ", \"") + key + "\"";
  if (!others.empty())
    throw plan_id_error(
        "give either \"plan_id\" or a path (entry_point with control_points or "
        "tips), not both; the body also has " +
        others);
  const api::json& v = doc["plan_id"];
  static const std::regex kPlanId("pl_[0-9a-f]{32}");
  if (!v.is_string() || !std::regex_match(v.get<std::string>(), kPlanId))
    throw plan_id_error("must be a plan id: \"pl_\" and 32 lowercase hex digits");
  return v.get<std::string>();
}

// A succeeded plan's poses. Its request and result are the server's own
// records: an error reading them is a 500, not the client's 422.
api::FidelityPath stored_plan_path(const api::PlanResource& plan, const Scene& scene) {
  try {
    const PlanRequest request = api::parse_plan_request(plan.request, scene);
    return api::fidelity_path_of_plan(
        api::read_plan_export(plan.id, request, *plan.result, scene, "/result"), request.engine);
  } catch (const api::ValidationError& e) {
    throw std::runtime_error("plan " + plan.id + " as stored: " + e.what());
  }
}

// The poses of {"plan_id": ...}; nullopt once a 409 is written.
std::optional<api::FidelityPath> plan_path(Services& s, const std::string& scene_id,
                                           const Scene& scene, const api::json& doc,
                                           httplib::Response& res) {
  const std::string plan_id = plan_id_field(doc);
  const auto text = s.jobs.resource_text(plan_id);
  if (!text) throw plan_id_error("no plan with id '" + plan_id + "'");
  const api::PlanResource plan = api::plan_resource_from_json(api::json::parse(*text));
  if (plan.scene_id != scene_id)
    throw plan_id_error("plan '" + plan_id + "' is of scene '" + plan.scene_id + "', not of '" +
                        scene_id + "'");
  if (plan.status != api::PlanState::succeeded || !plan.result) {
    send_problem(res, 409, "conflict", "Conflict",
                 "plan '" + plan_id + "' is " + api::plan_state_name(plan.status) +
                     "; only a plan that succeeded has a path to measure");
    return std::nullopt;
  }
  return stored_plan_path(plan, scene);
}

// In the request's thread, as an import is: the plan workers' pool is not
// shared, so a fidelity report never delays a plan's tasks.
void fidelity_on_scene(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto scene = s.scenes.get(id);
  if (!scene) return scene_not_found(res, id);
  const auto doc = json_body(req, res);
  if (!doc) return;
  const auto text = stored_sources(s, id, res);
  if (!text) return;
  const bool by_plan = doc->is_object() && doc->contains("plan_id");
  std::optional<api::FidelityPath> path;
  try {
    path = by_plan ? plan_path(s, id, *scene, *doc, res) : api::parse_fidelity_path(*doc, *scene);
  } catch (const api::ValidationError& e) {
    return send_validation_problem(res, e);
  }
  if (!path) return;
  const auto start = std::chrono::steady_clock::now();
  // A stored text that does not decode throws std::runtime_error: a 500.
  const api::SourceDistances distances(*scene, api::parse_source_surfaces_text(*text));
  const FidelityOptions options;
  const FidelityReport report = api::measure_path_fidelity(*scene, distances, *path, options);
  api::json body = api::fidelity_report_to_json(report, *scene, distances, options);
  body["scene_id"] = id;
  if (by_plan) body["plan_id"] = (*doc)["plan_id"];
  log_info("scene " + id + " fidelity: " + std::to_string(path->tips.size()) + " poses in " +
           ms_text(ms_since(start)));
  send_json(res, 200, body);
}

void get_sources(Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto text = stored_sources(s, id, res);
  if (!text) return;
  send_json(res, 200, api::source_surfaces_json_text(api::parse_source_surfaces_text(*text)));
}

}  // namespace

std::vector<Route> fidelity_routes(Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  return {
      {std::string(kScenePath) + "/fidelity",
       "/v1/scenes/{id}/fidelity",
       {{"POST", [&s](R req, W res) { fidelity_on_scene(s, req, res); }}}},
      {std::string(kScenePath) + "/sources",
       "/v1/scenes/{id}/sources",
       {{"GET", [&s](R req, W res) { get_sources(s, req, res); }}}},
  };
}

}  // namespace mirsplan::server

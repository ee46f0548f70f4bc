// GET /v1/plans/{id}/export?format=slicer|stl|csv (issue 27, item 7): a
// finished plan as a file for 3D Slicer and other tools, written by the api
// (plan_export.h) exactly as `mirsplan export` writes it. Port searches are
// not plans: their ids do not match the route (404).
#include <mirsplan/api/plan_export.h>
#include <mirsplan/api/resources.h>

#include "server/http/http_support.h"

namespace mirsplan::server {
namespace {

// ?format=: required, one of the api's formats; nullopt once a 400 is written.
std::optional<api::ExportFormat> format_parameter(const httplib::Request& req,
                                                  httplib::Response& res) {
  const std::string names = api::export_format_names();
  if (!req.has_param("format")) {
    send_problem(res, 400, "bad-request", "Bad query parameter",
                 "format is required: one of " + names);
    return std::nullopt;
  }
  const std::string value = req.get_param_value("format");
  const auto format = api::parse_export_format(value);
  if (!format)
    send_problem(res, 400, "bad-request", "Bad query parameter",
                 "format must be one of " + names + ", got '" + value + "'");
  return format;
}

void export_plan(Services& s, const httplib::Request& req, httplib::Response& res) {
  const auto format = format_parameter(req, res);
  if (!format) return;
  const std::string id = req.matches[1];
  const auto text = s.jobs.resource_text(id);
  if (!text)
    return send_problem(res, 404, "not-found", "Not found", "no plan with id '" + id + "'");
  const api::PlanResource plan = api::plan_resource_from_json(api::json::parse(*text));
  if (!api::is_final(plan.status) || !plan.result)
    return send_problem(res, 409, "conflict", "Conflict",
                        "plan '" + id + "' is " + api::plan_state_name(plan.status) +
                            " and has no result to export; a finished plan with a result can be "
                            "exported");
  const auto scene = s.scenes.get(plan.scene_id);
  if (!scene)
    return send_problem(res, 409, "conflict", "Conflict",
                        "the scene '" + plan.scene_id + "' of plan '" + id +
                            "' was deleted; an export needs its objects and coordinate_system");
  // Finished plans and scenes never change: the id and the format name the bytes.
  const std::string etag = "\"" + id + "-" + api::export_format_name(*format) + "-v1\"";
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "private, no-cache");
  if (etag_matches(req, etag)) {
    res.status = 304;
    return;
  }
  // The request and result are the server's own records: an error reading
  // them is a 500 (the exception handler's), not the client's.
  const PlanRequest request = api::parse_plan_request(plan.request, *scene);
  const api::ExportedFile file = api::export_plan(
      api::read_plan_export(id, request, *plan.result, *scene, "/result"), *scene, *format);
  res.status = 200;
  res.set_header("Content-Disposition", "attachment; filename=\"" + id + file.suffix + "\"");
  set_body(res, file.content, file.media_type);
}

}  // namespace

std::vector<Route> export_routes(Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  return {{"/v1/plans/(pl_[0-9a-f]{32})/export",
           "/v1/plans/{id}/export",
           {{"GET", [&s](R req, W res) { export_plan(s, req, res); }}}}};
}

}  // namespace mirsplan::server

#include <stdexcept>

#include <mirsplan/api/resources.h>

#include "json/json_writer.h"

namespace mirsplan::api {
namespace {

json box_to_json(const Box& b) {
  return {{"min", vec3_to_json(b.min)}, {"max", vec3_to_json(b.max)}};
}

json optional_text(const std::optional<std::string>& s) { return s ? json(*s) : json(nullptr); }

}  // namespace

json scene_summary_to_json(const std::string& id, const std::string& created_at,
                           const Scene& scene) {
  json objects = json::array();
  std::size_t total_parts = 0, total_points = 0;
  for (const Object& o : scene.objects()) {
    std::size_t points = 0, hull_vertices = 0;
    for (const Part& p : o.parts)
      points += p.point_count, hull_vertices += p.hull.vertices().size();
    objects.push_back(
        {{"name", o.name},
         {"stiffness", o.stiffness},
         {"max_penetration", o.max_penetration ? json(*o.max_penetration) : json(nullptr)},
         {"parts", o.parts.size()},
         {"points", points},
         {"hull_vertices", hull_vertices},
         {"bounds", box_to_json(o.bounds)}});
    total_parts += o.parts.size();
    total_points += points;
  }
  json summary = {{"id", id},
                  {"name", scene.name()},
                  {"created_at", created_at},
                  {"objects", objects},
                  {"parts", total_parts},
                  {"points", total_points},
                  {"bounds", box_to_json(scene.bounds())}};
  // Only when the scene says: a summary of a scene without it is as before.
  if (!scene.coordinate_system().empty()) summary["coordinate_system"] = scene.coordinate_system();
  return summary;
}

JobKind job_kind_of_id(const std::string& id) {
  return id.compare(0, 3, "ps_") == 0 ? JobKind::port_search : JobKind::plan;
}

const char* job_kind_name(JobKind kind) {
  return kind == JobKind::port_search ? "port_search" : "plan";
}

json progress_to_json(const PlanProgress& p, JobKind kind) {
  const json best = p.best_cost ? json(*p.best_cost) : json(nullptr);
  if (kind == JobKind::port_search)
    return {{"candidates_done", p.candidates_done},
            {"candidates_total", p.candidates_total},
            {"best_cost", best},
            {"best_feasible", p.best_feasible},
            {"elapsed_ms", p.elapsed_ms}};
  return {{"evaluations", p.evaluations},
          {"best_cost", best},
          {"restarts", p.restarts},
          {"elapsed_ms", p.elapsed_ms}};
}

const char* plan_state_name(PlanState state) {
  switch (state) {
    case PlanState::queued:
      return "queued";
    case PlanState::running:
      return "running";
    case PlanState::succeeded:
      return "succeeded";
    case PlanState::failed:
      return "failed";
    case PlanState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::optional<PlanState> parse_plan_state(const std::string& name) {
  for (PlanState state : kPlanStates) {
    if (name == plan_state_name(state)) return state;
  }
  return std::nullopt;
}

bool is_final(PlanState state) {
  return state == PlanState::succeeded || state == PlanState::failed ||
         state == PlanState::cancelled;
}

json plan_resource_to_json(const PlanResource& p) {
  return {{"id", p.id},
          {"scene_id", p.scene_id},
          {"status", plan_state_name(p.status)},
          {"attempts", p.attempts},
          {"request", p.request},
          {"progress", progress_to_json(p.progress, p.kind)},
          {"created_at", p.created_at},
          {"started_at", optional_text(p.started_at)},
          {"finished_at", optional_text(p.finished_at)},
          {"result", p.result ? *p.result : json(nullptr)},
          {"error", p.error ? json{{"reason", p.error->reason}, {"message", p.error->message}}
                            : json(nullptr)}};
}

PlanResource plan_resource_from_json(const json& doc) {
  try {
    PlanResource p;
    p.id = doc.at("id").get<std::string>();
    p.kind = job_kind_of_id(p.id);
    p.scene_id = doc.at("scene_id").get<std::string>();
    const auto status = parse_plan_state(doc.at("status").get<std::string>());
    if (!status) throw std::runtime_error("unknown status");
    p.status = *status;
    p.attempts = doc.value("attempts", 0);  // records from before attempts were counted
    p.request = doc.at("request");
    const json& progress = doc.at("progress");
    if (p.kind == JobKind::port_search) {
      p.progress.candidates_done = progress.at("candidates_done").get<int>();
      p.progress.candidates_total = progress.at("candidates_total").get<int>();
      p.progress.best_feasible = progress.at("best_feasible").get<bool>();
    } else {
      p.progress.evaluations = progress.at("evaluations").get<long>();
      p.progress.restarts = progress.at("restarts").get<int>();
    }
    if (!progress.at("best_cost").is_null())
      p.progress.best_cost = progress.at("best_cost").get<double>();
    p.progress.elapsed_ms = progress.at("elapsed_ms").get<double>();
    p.created_at = doc.at("created_at").get<std::string>();
    const auto text = [&](const char* key) -> std::optional<std::string> {
      const json& v = doc.at(key);
      return v.is_null() ? std::nullopt : std::optional<std::string>(v.get<std::string>());
    };
    p.started_at = text("started_at");
    p.finished_at = text("finished_at");
    if (!doc.at("result").is_null()) p.result = doc.at("result");
    if (const json& e = doc.at("error"); !e.is_null())
      p.error = PlanError{e.at("reason").get<std::string>(), e.at("message").get<std::string>()};
    return p;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("a stored plan record is malformed: ") + e.what());
  }
}

json problem_to_json(const std::string& kind, const std::string& title, int status,
                     const std::string& detail, const std::vector<FieldError>& errors,
                     const std::string& request_id) {
  json problem = {{"type", "urn:mirsplan:problem:" + kind},
                  {"title", title},
                  {"status", status},
                  {"detail", detail},
                  {"request_id", request_id}};
  if (!errors.empty()) {
    json list = json::array();
    for (const FieldError& e : errors)
      list.push_back({{"pointer", e.pointer}, {"message", e.message}});
    problem["errors"] = list;
  }
  return problem;
}

}  // namespace mirsplan::api

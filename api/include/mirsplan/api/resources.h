// The HTTP service's resources (see /openapi.yaml): scene summaries, plan
// resources, progress and problem details (RFC 9457). The server fills them;
// only the api knows how they are written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/optimizer.h>
#include <mirsplan/scene.h>

namespace mirsplan::api {

json scene_summary_to_json(const std::string& id, const std::string& created_at,
                           const Scene& scene);

// GET /v1/scenes/{id}/geometry: the bounds, and every object's stiffness,
// max_penetration (null when none) and parts, each part its hull as flat
// "vertices" [x0,y0,z0, ...] and outward "triangles" [i0,j0,k0, ...]; with
// `spec` (the scene as given, the same objects and parts) each part's surface
// "points" too. Compact, keys sorted.
std::string scene_geometry_text(const std::string& id, const Scene& scene, const SceneSpec* spec);

// The jobs on the queue: plans, and port searches (issue 14), which run many
// plans. Their ids say which: "pl_..." and "ps_...".
enum class JobKind { plan, port_search };
JobKind job_kind_of_id(const std::string& id);
const char* job_kind_name(JobKind kind);  // "plan" | "port_search", as the store spells it

struct PlanProgress {
  long evaluations = 0;             // plans
  std::optional<double> best_cost;  // a port search: the best port's objective so far
  int restarts = 0;                 // plans
  double elapsed_ms = 0.0;
  int candidates_done = 0, candidates_total = 0;  // port searches
  bool best_feasible = false;                     // port searches
};
// A plan's {evaluations, best_cost, restarts, elapsed_ms}; a port search's
// {candidates_done, candidates_total, best_cost, best_feasible, elapsed_ms}.
json progress_to_json(const PlanProgress& progress, JobKind kind = JobKind::plan);

struct PlanError {
  std::string reason;  // interrupted | internal (scene_deleted: earlier versions' plans)
  std::string message;
};

// A plan job's state. The wire and the store spell it plan_state_name().
enum class PlanState { queued, running, succeeded, failed, cancelled };
constexpr PlanState kPlanStates[] = {PlanState::queued, PlanState::running, PlanState::succeeded,
                                     PlanState::failed, PlanState::cancelled};
const char* plan_state_name(PlanState state);
std::optional<PlanState> parse_plan_state(const std::string& name);
// succeeded, failed and cancelled: the job will not change again.
bool is_final(PlanState state);

// A job on the queue: a plan, or a port search (then `request` is
// port_search_request_to_json and `result` port_search_result_to_json).
struct PlanResource {
  JobKind kind = JobKind::plan;  // from the id when read back
  std::string id, scene_id;
  PlanState status = PlanState::queued;
  int attempts = 0;  // times a worker started it (a re-run after a crash counts again)
  json request;      // as run (plan_request_to_json)
  PlanProgress progress;
  std::string created_at;
  std::optional<std::string> started_at, finished_at;
  std::optional<json> result;  // plan_result_to_json
  std::optional<PlanError> error;
};
json plan_resource_to_json(const PlanResource& plan);
// The inverse, for a record the server wrote itself (the store's text);
// throws std::runtime_error when a field is missing or of the wrong type.
PlanResource plan_resource_from_json(const json& doc);

// application/problem+json: type urn:mirsplan:problem:<kind>.
json problem_to_json(const std::string& kind, const std::string& title, int status,
                     const std::string& detail, const std::vector<FieldError>& errors,
                     const std::string& request_id);

}  // namespace mirsplan::api

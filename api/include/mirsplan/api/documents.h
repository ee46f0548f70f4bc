// The documents of the wire format (JSON <-> core types). The CLI and the
// server both parse with these, so a file `mirsplan plan` accepts is exactly
// a body `POST /v1/plans` accepts. Every parse collects all errors and throws
// ValidationError; unknown fields are errors.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/api/errors.h>
#include <mirsplan/planner.h>
#include <mirsplan/scene.h>

namespace mirsplan::api {

using json = nlohmann::json;

// Parses text as JSON; a syntax error becomes a ValidationError at pointer "".
json parse_json_text(const std::string& text);

// Scene document: {"name"?, "objects": [{"name", "stiffness", "max_penetration"?,
// "parts": [{"points": [[x,y,z], ...]}, ...]}]}; "points" on an object is
// shorthand for one part.
SceneSpec parse_scene(const json& doc);
// Builds the hulls; a degenerate part becomes a ValidationError whose pointer
// is /objects/i/parts/j/points (or /objects/i/points for the shorthand form,
// when `doc` is given and used it).
Scene build_scene(const SceneSpec& spec, const json* doc = nullptr);
json scene_to_json(const SceneSpec& spec);

// Plan request; defaults filled, the box defaulting to the scene bounds grown
// by kDefaultBoxMargin; start and goal must lie inside the box.
// `extra_fields` are top-level names the caller handles itself (the server's
// "scene_id"); they are accepted and ignored here.
PlanRequest parse_plan_request(const json& doc, const Scene& scene,
                               const std::vector<std::string>& extra_fields = {});
json plan_request_to_json(
    const PlanRequest& request);  // as run, every default explicit but the zero terms

EvaluateRequest parse_evaluate_request(const json& doc, const Scene& scene,
                                       const std::vector<std::string>& extra_fields = {});
json evaluate_request_to_json(const EvaluateRequest& request);

// In every trace sample, pd_by_object lists only the objects with pd > 0.
json plan_result_to_json(const PlanResult& result, const Scene& scene);
// The evaluate answer as JSON text, exactly json::dump(indent) of the document
// (indent < 0: compact), written without building it: traces run to 100,000
// samples. `with_trace` is the request's "trace"; without it the answer has
// no "trace" key.
std::string evaluate_result_text(const EvaluateResult& result, const Scene& scene, bool with_trace,
                                 int indent = -1);

}  // namespace mirsplan::api

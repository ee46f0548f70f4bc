// The documents of the wire format (JSON <-> core types). The CLI and the
// server both parse with these, so a file `mirsplan plan` accepts is exactly
// a body `POST /v1/plans` accepts. Every parse collects all errors and throws
// ValidationError; unknown fields are errors.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/api/errors.h>
#include <mirsplan/planner.h>
#include <mirsplan/port_search.h>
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
// when `doc` is given and used it). With a runner the hulls are built in parallel.
Scene build_scene(const SceneSpec& spec, const json* doc = nullptr,
                  const TaskRunner* runner = nullptr);
json scene_to_json(const SceneSpec& spec);

// The fast path for large scenes, without a JSON tree of the points: for a
// valid scene document, exactly parse_scene(parse_json_text(text)); nullopt
// for any other text (then those two give the errors).
std::optional<SceneSpec> read_valid_scene_text(std::string_view text);
// read_valid_scene_text, else parse_json_text and parse_scene (ValidationError).
SceneSpec parse_scene_text(const std::string& text);
// build_scene for a spec read from `text`: the text is parsed into a tree
// only when a part is degenerate, to point at it in the form it was given.
Scene build_scene_from_text(const SceneSpec& spec, const std::string& text,
                            const TaskRunner* runner = nullptr);
// scene_to_json(spec).dump(), byte for byte, written without the tree.
std::string scene_text(const SceneSpec& spec);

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

// Port search request (issue 14): goal, candidates (points with optional
// outward normals, or a triangle surface sampled at "spacing" mm, optionally
// within "radius" of "near"), the rules, and the plan request's settings.
PortSearchRequest parse_port_search_request(const json& doc, const Scene& scene,
                                            const std::vector<std::string>& extra_fields = {});
// The request as run: every default explicit, the candidates as points with
// their normals (a surface as sampled), so that parsing it gives the same
// request bit for bit; the server stores and serves this form.
json port_search_request_to_json(const PortSearchRequest& request);
// The answer: counts, the ranked ports (each with the plain plan request that
// reproduces its plan), and every candidate's outcome for a heat map.
json port_search_result_to_json(const PortSearchResult& result, const PortSearchRequest& request,
                                const Scene& scene);

// In every trace sample, pd_by_object lists only the objects with pd > 0.
json plan_result_to_json(const PlanResult& result, const Scene& scene);
// The evaluate answer as JSON text, exactly json::dump(indent) of the document
// (indent < 0: compact), written without building it: traces run to 100,000
// samples. `with_trace` is the request's "trace"; without it the answer has
// no "trace" key.
std::string evaluate_result_text(const EvaluateResult& result, const Scene& scene, bool with_trace,
                                 int indent = -1);

}  // namespace mirsplan::api

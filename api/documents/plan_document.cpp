// The plan request: problem (entry, start, goal, box), trajectory (degree,
// steps), probe, optimiser and engine, every omitted field at its core default.
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/bezier.h>
#include <mirsplan/optimizer.h>

#include "documents/plan_settings.h"
#include "documents/probe_document.h"
#include "documents/request_limits.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"
#include "json/json_writer.h"
#include "json/message_text.h"

namespace mirsplan::api {

namespace {

// The first and last point of a warm start may differ from start and goal by
// this much (mm, per coordinate), so that a client which prints a previous
// result's points with a digit less still matches; the plan uses start and goal.
constexpr double kEndpointTolerance = 1e-9;

// What the warm start's points are checked against; a field that failed to
// parse is absent, so its own error is not repeated here.
struct WarmStartContext {
  std::optional<int> degree;
  std::optional<Vec3> start, goal;
  std::optional<Box> box;
  bool default_box = false;
};

// All degree+1 points, the first at start and the last at goal (replaced by
// them exactly), the interior ones inside the box; empty on any error.
std::vector<Vec3> read_warm_start(const json& value, const WarmStartContext& c, ErrorList& errors) {
  const std::string pointer = "/optimizer/initial/control_points";
  if (!read_array(value, pointer, errors)) return {};
  const std::size_t count = value.size();
  if (count > static_cast<std::size_t>(kMaxDegree) + 1 ||
      (c.degree && count != static_cast<std::size_t>(*c.degree) + 1)) {
    errors.add(pointer, std::to_string(count) + " control points, must be degree + 1 = " +
                            (c.degree ? std::to_string(*c.degree + 1) : std::string("2 to 16")));
    return {};
  }
  std::vector<Vec3> points;
  const std::size_t errors_before = errors.count();
  for (std::size_t i = 0; i < count; ++i) {
    if (auto p = read_vec3(value[i], child_pointer(pointer, i), errors)) points.push_back(*p);
  }
  if (!c.degree || points.size() != count) return {};
  const auto check_end = [&](std::size_t i, const std::optional<Vec3>& expected, const char* name) {
    if (expected && (points[i] - *expected).cwiseAbs().maxCoeff() > kEndpointTolerance) {
      errors.add(child_pointer(pointer, i), format_vec3(points[i]) + " must equal " + name + " " +
                                                format_vec3(*expected) + " (within 1e-9 mm)");
    }
  };
  check_end(0, c.start, "start");
  check_end(count - 1, c.goal, "goal");
  if (c.box) {
    for (std::size_t i = 1; i + 1 < count; ++i)
      check_inside(points[i], child_pointer(pointer, i), *c.box, c.default_box, errors);
  }
  if (errors.count() != errors_before || !c.start || !c.goal) return {};
  points.front() = *c.start;
  points.back() = *c.goal;
  return points;
}

}  // namespace

PlanRequest parse_plan_request(const json& doc, const Scene& scene,
                               const std::vector<std::string>& extra_fields) {
  ErrorList errors;
  std::vector<std::string> fields = {"entry_point", "start", "goal"};
  fields.insert(fields.end(), plan_setting_fields().begin(), plan_setting_fields().end());
  ObjectReader reader(doc, "", errors, fields, extra_fields);
  PlanRequest request;
  std::optional<Vec3> entry, start, goal;
  if (const json* v = reader.require("entry_point")) entry = read_vec3(*v, "/entry_point", errors);
  if (const json* v = reader.require("start")) start = read_vec3(*v, "/start", errors);
  if (const json* v = reader.require("goal")) goal = read_vec3(*v, "/goal", errors);
  if (entry) request.entry_point = *entry;
  if (start) request.start = *start;
  if (goal) request.goal = *goal;

  const TrajectoryAndBox read = read_trajectory_and_box(reader, scene, errors, request);
  WarmStartContext warm_context;
  warm_context.degree = read.degree;
  if (read.box_valid) {
    check_inside(start, "/start", request.bounding_box, read.default_box, errors);
    check_inside(goal, "/goal", request.bounding_box, read.default_box, errors);
    warm_context.box = request.bounding_box;
  }
  warm_context.start = start;
  warm_context.goal = goal;
  warm_context.default_box = read.default_box;
  if (const json* warm_points = read_terms_probe_optimizer_engine(reader, errors, request))
    request.initial_control_points = read_warm_start(*warm_points, warm_context, errors);

  errors.throw_if_any();
  return request;
}

json plan_request_to_json(const PlanRequest& request) {
  const OptimizerOptions& o = request.optimizer;
  json optimizer = {{"method", o.method},     {"initial", initial_name(o.initial)},
                    {"seed", o.seed},         {"max_evaluations", o.max_evaluations},
                    {"restarts", o.restarts}, {"tolerance", o.tolerance}};
  if (!request.initial_control_points.empty())
    optimizer["initial"] = {{"control_points", vec3_list_to_json(request.initial_control_points)}};
  if (o.time_limit_ms) optimizer["time_limit_ms"] = *o.time_limit_ms;
  json doc = {{"entry_point", vec3_to_json(request.entry_point)},
              {"start", vec3_to_json(request.start)},
              {"goal", vec3_to_json(request.goal)},
              {"degree", request.degree},
              {"steps", request.steps},
              {"bounding_box",
               {{"min", vec3_to_json(request.bounding_box.min)},
                {"max", vec3_to_json(request.bounding_box.max)}}},
              {"probe", probe_to_json(request.probe)},
              {"optimizer", std::move(optimizer)},
              {"engine", request.engine}};
  // Written only when set, so a request without them reads back unchanged.
  if (request.terms.safety_margin > 0.0) doc["safety_margin"] = request.terms.safety_margin;
  if (request.terms.length_weight > 0.0) doc["length_weight"] = request.terms.length_weight;
  return doc;
}

}  // namespace mirsplan::api

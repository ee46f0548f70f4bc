// The plan request: problem (entry, start, goal, box), trajectory (degree,
// steps), probe, optimiser and engine, every omitted field at its core default.
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/bezier.h>
#include <mirsplan/optimizer.h>

#include "json_pointer.h"
#include "json_reader.h"
#include "json_writer.h"
#include "message_text.h"
#include "probe_document.h"
#include "request_limits.h"

namespace mirsplan::api {

namespace {

const char* initial_name(InitialTrajectory initial) {
  return initial == InitialTrajectory::straight ? "straight" : "random";
}

// Returns whether *box holds a valid box (both corners, min <= max).
bool read_box(const json& value, ErrorList& errors, Box* box) {
  ObjectReader reader(value, "/bounding_box", errors, {"min", "max"});
  std::optional<Vec3> min, max;
  if (const json* v = reader.require("min")) min = read_vec3(*v, reader.pointer_to("min"), errors);
  if (const json* v = reader.require("max")) max = read_vec3(*v, reader.pointer_to("max"), errors);
  if (!min || !max) return false;
  bool ordered = true;
  for (int k = 0; k < 3; ++k) {
    if ((*min)[k] > (*max)[k]) {
      errors.add(reader.pointer_to("min"), std::string("min.") + axis_name(k) + " (" +
                                               format_number((*min)[k]) + ") is greater than max." +
                                               axis_name(k) + " (" + format_number((*max)[k]) +
                                               ")");
      ordered = false;
    }
  }
  if (ordered) *box = Box{*min, *max};
  return ordered;
}

// The first and last point of a warm start may differ from start and goal by
// this much (mm, per coordinate), so that a client which prints a previous
// result's points with a digit less still matches; the plan uses start and goal.
constexpr double kEndpointTolerance = 1e-9;

// `initial` is a name or {"control_points": [...]}; the points are returned in
// *warm_points, to be checked once degree, start, goal and box are known.
void read_initial(const json& value, const std::string& pointer, ErrorList& errors,
                  OptimizerOptions* options, const json** warm_points) {
  if (value.is_object()) {
    ObjectReader reader(value, pointer, errors, {"control_points"});
    *warm_points = reader.require("control_points");
    return;
  }
  if (!value.is_string()) {
    errors.add(pointer,
               "must be \"random\", \"straight\" or {\"control_points\": [[x, y, z], ...]}");
    return;
  }
  const std::vector<std::string> names = {initial_name(InitialTrajectory::random),
                                          initial_name(InitialTrajectory::straight)};
  if (auto name = read_choice(value, pointer, errors, names, "initial trajectory")) {
    options->initial =
        *name == "straight" ? InitialTrajectory::straight : InitialTrajectory::random;
  }
}

void read_optimizer(const json& value, ErrorList& errors, OptimizerOptions* options,
                    const json** warm_points) {
  ObjectReader reader(
      value, "/optimizer", errors,
      {"method", "initial", "seed", "max_evaluations", "restarts", "tolerance", "time_limit_ms"});
  if (const json* v = reader.get("method")) {
    if (auto name =
            read_choice(*v, reader.pointer_to("method"), errors, optimizer_names(), "method")) {
      options->method = *name;
    }
  }
  if (const json* v = reader.get("initial")) {
    read_initial(*v, reader.pointer_to("initial"), errors, options, warm_points);
  }
  if (const json* v = reader.get("seed")) {
    if (auto seed = read_unsigned(*v, reader.pointer_to("seed"), errors)) options->seed = *seed;
  }
  if (const json* v = reader.get("max_evaluations")) {
    if (auto n =
            read_integer(*v, reader.pointer_to("max_evaluations"), errors, 1, kMaxEvaluations)) {
      options->max_evaluations = static_cast<long>(*n);
    }
  }
  if (const json* v = reader.get("restarts")) {
    if (auto n = read_integer(*v, reader.pointer_to("restarts"), errors, 0, kMaxRestarts)) {
      options->restarts = static_cast<int>(*n);
    }
  }
  if (const json* v = reader.get("tolerance")) {
    if (auto t = read_number(*v, reader.pointer_to("tolerance"), errors, greater_than(0.0)))
      options->tolerance = *t;
  }
  if (const json* v = reader.get("time_limit_ms")) {
    options->time_limit_ms =
        read_number(*v, reader.pointer_to("time_limit_ms"), errors, greater_than(0.0));
  }
}

// Start and goal are P_0 and P_d; the box bounds the whole path (model item 7).
void check_inside(const std::optional<Vec3>& p, const std::string& pointer, const Box& box,
                  bool default_box, ErrorList& errors) {
  if (!p || box.contains(*p)) return;
  const std::string which =
      default_box ? "the default box (scene bounds + " + format_number(kDefaultBoxMargin) + " mm)"
                  : std::string("the given bounding box");
  errors.add(pointer, format_vec3(*p) + " is outside " + which + ", min " + format_vec3(box.min) +
                          ", max " + format_vec3(box.max));
}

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
  ObjectReader reader(doc, "", errors,
                      {"entry_point", "start", "goal", "degree", "steps", "bounding_box", "probe",
                       "optimizer", "engine", "safety_margin", "length_weight"},
                      extra_fields);
  PlanRequest request;
  std::optional<Vec3> entry, start, goal;
  if (const json* v = reader.require("entry_point")) entry = read_vec3(*v, "/entry_point", errors);
  if (const json* v = reader.require("start")) start = read_vec3(*v, "/start", errors);
  if (const json* v = reader.require("goal")) goal = read_vec3(*v, "/goal", errors);
  if (entry) request.entry_point = *entry;
  if (start) request.start = *start;
  if (goal) request.goal = *goal;

  WarmStartContext warm_context;
  warm_context.degree = request.degree;
  if (const json* v = reader.get("degree")) {
    auto d = read_integer(*v, "/degree", errors, kMinDegree, kMaxDegree);
    if (d) request.degree = static_cast<int>(*d);
    warm_context.degree = d ? std::optional<int>(request.degree) : std::nullopt;
  }
  if (const json* v = reader.get("steps")) {
    if (auto s = read_integer(*v, "/steps", errors, kMinSteps, kMaxSteps))
      request.steps = static_cast<int>(*s);
  }

  const json* box = reader.get("bounding_box");
  bool box_valid = true;
  if (box != nullptr) {
    box_valid = read_box(*box, errors, &request.bounding_box);
  } else {
    request.bounding_box = scene.bounds().grown(kDefaultBoxMargin);
  }
  if (box_valid) {
    check_inside(start, "/start", request.bounding_box, box == nullptr, errors);
    check_inside(goal, "/goal", request.bounding_box, box == nullptr, errors);
    warm_context.box = request.bounding_box;
  }
  warm_context.start = start;
  warm_context.goal = goal;
  warm_context.default_box = box == nullptr;

  // Optional terms of the objective beyond G (core/objective.h); 0 = off.
  if (const json* v = reader.get("safety_margin")) {
    if (auto m = read_number(*v, "/safety_margin", errors, at_least(0.0)))
      request.terms.safety_margin = *m;
  }
  if (const json* v = reader.get("length_weight")) {
    if (auto w = read_number(*v, "/length_weight", errors, at_least(0.0)))
      request.terms.length_weight = *w;
  }

  bool shape_known = true;
  if (const json* v = reader.get("probe"))
    shape_known = read_probe(*v, "/probe", errors, &request.probe);
  const json* warm_points = nullptr;
  if (const json* v = reader.get("optimizer"))
    read_optimizer(*v, errors, &request.optimizer, &warm_points);
  if (warm_points)
    request.initial_control_points = read_warm_start(*warm_points, warm_context, errors);
  read_engine(reader.get("engine"), "/engine", errors, shape_known ? &request.probe.shape : nullptr,
              &request.engine);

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

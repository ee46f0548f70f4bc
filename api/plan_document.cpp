// The plan request: problem (entry, start, goal, box), trajectory (degree,
// steps), probe, optimiser and engine, every omitted field at its core default.
#include <string>
#include <vector>

#include "api/documents.h"
#include "api/json_reader.h"
#include "api/json_writer.h"
#include "api/message_text.h"
#include "api/probe_document.h"
#include "api/request_limits.h"
#include "core/bezier.h"
#include "core/optimizer.h"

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
                                               axis_name(k) + " (" + format_number((*max)[k]) + ")");
      ordered = false;
    }
  }
  if (ordered) *box = Box{*min, *max};
  return ordered;
}

void read_optimizer(const json& value, ErrorList& errors, OptimizerOptions* options) {
  ObjectReader reader(
      value, "/optimizer", errors,
      {"method", "initial", "seed", "max_evaluations", "restarts", "tolerance", "time_limit_ms"});
  if (const json* v = reader.get("method")) {
    if (auto name = read_choice(*v, reader.pointer_to("method"), errors, optimizer_names(), "method")) {
      options->method = *name;
    }
  }
  if (const json* v = reader.get("initial")) {
    const std::vector<std::string> names = {initial_name(InitialTrajectory::random),
                                            initial_name(InitialTrajectory::straight)};
    if (auto name = read_choice(*v, reader.pointer_to("initial"), errors, names, "initial trajectory")) {
      options->initial = *name == "straight" ? InitialTrajectory::straight : InitialTrajectory::random;
    }
  }
  if (const json* v = reader.get("seed")) {
    if (auto seed = read_unsigned(*v, reader.pointer_to("seed"), errors)) options->seed = *seed;
  }
  if (const json* v = reader.get("max_evaluations")) {
    if (auto n = read_integer(*v, reader.pointer_to("max_evaluations"), errors, 1, kMaxEvaluations)) {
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
    options->time_limit_ms = read_number(*v, reader.pointer_to("time_limit_ms"), errors, greater_than(0.0));
  }
}

// Start and goal are P_0 and P_d; the box bounds the whole path (model item 7).
void check_inside(const std::optional<Vec3>& p, const std::string& pointer, const Box& box, bool default_box,
                  ErrorList& errors) {
  if (!p || box.contains(*p)) return;
  const std::string which =
      default_box ? "the default box (scene bounds + " + format_number(kDefaultBoxMargin) + " mm)"
                  : std::string("the given bounding box");
  errors.add(pointer, format_vec3(*p) + " is outside " + which + ", min " + format_vec3(box.min) + ", max " +
                          format_vec3(box.max));
}

}  // namespace

PlanRequest parse_plan_request(const json& doc, const Scene& scene,
                               const std::vector<std::string>& extra_fields) {
  ErrorList errors;
  ObjectReader reader(
      doc, "", errors,
      {"entry_point", "start", "goal", "degree", "steps", "bounding_box", "probe", "optimizer", "engine",
       "safety_margin", "length_weight"},
      extra_fields);
  PlanRequest request;
  std::optional<Vec3> entry, start, goal;
  if (const json* v = reader.require("entry_point")) entry = read_vec3(*v, "/entry_point", errors);
  if (const json* v = reader.require("start")) start = read_vec3(*v, "/start", errors);
  if (const json* v = reader.require("goal")) goal = read_vec3(*v, "/goal", errors);
  if (entry) request.entry_point = *entry;
  if (start) request.start = *start;
  if (goal) request.goal = *goal;

  if (const json* v = reader.get("degree")) {
    if (auto d = read_integer(*v, "/degree", errors, kMinDegree, kMaxDegree))
      request.degree = static_cast<int>(*d);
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
  }

  // Optional terms of the objective beyond G (core/objective.h); 0 = off.
  if (const json* v = reader.get("safety_margin")) {
    if (auto m = read_number(*v, "/safety_margin", errors, at_least(0.0))) request.terms.safety_margin = *m;
  }
  if (const json* v = reader.get("length_weight")) {
    if (auto w = read_number(*v, "/length_weight", errors, at_least(0.0))) request.terms.length_weight = *w;
  }

  bool shape_known = true;
  if (const json* v = reader.get("probe")) shape_known = read_probe(*v, "/probe", errors, &request.probe);
  if (const json* v = reader.get("optimizer")) read_optimizer(*v, errors, &request.optimizer);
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
  if (o.time_limit_ms) optimizer["time_limit_ms"] = *o.time_limit_ms;
  json doc = {
      {"entry_point", vec3_to_json(request.entry_point)},
      {"start", vec3_to_json(request.start)},
      {"goal", vec3_to_json(request.goal)},
      {"degree", request.degree},
      {"steps", request.steps},
      {"bounding_box",
       {{"min", vec3_to_json(request.bounding_box.min)}, {"max", vec3_to_json(request.bounding_box.max)}}},
      {"probe", probe_to_json(request.probe)},
      {"optimizer", std::move(optimizer)},
      {"engine", request.engine}};
  // Written only when set, so a request without them reads back unchanged.
  if (request.terms.safety_margin > 0.0) doc["safety_margin"] = request.terms.safety_margin;
  if (request.terms.length_weight > 0.0) doc["length_weight"] = request.terms.length_weight;
  return doc;
}

}  // namespace mirsplan::api

// The fields a plan request shares with a port search (degree, steps,
// bounding_box, probe, optimizer, engine and the optional terms), read the
// same way for both so that one field means one thing everywhere.
#include "documents/plan_settings.h"

#include <mirsplan/bezier.h>
#include <mirsplan/optimizer.h>

#include "documents/probe_document.h"
#include "documents/request_limits.h"
#include "json/json_pointer.h"
#include "json/message_text.h"

namespace mirsplan::api {

namespace {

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

}  // namespace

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

const char* initial_name(InitialTrajectory initial) {
  return initial == InitialTrajectory::straight ? "straight" : "random";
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

const std::vector<std::string>& plan_setting_fields() {
  static const std::vector<std::string> fields = {"degree",        "steps",        "bounding_box",
                                                  "probe",         "optimizer",    "engine",
                                                  "safety_margin", "length_weight"};
  return fields;
}

TrajectoryAndBox read_trajectory_and_box(const ObjectReader& reader, const Scene& scene,
                                         ErrorList& errors, PlanRequest& request) {
  TrajectoryAndBox out;
  out.degree = request.degree;
  if (const json* v = reader.get("degree")) {
    auto d = read_integer(*v, "/degree", errors, kMinDegree, kMaxDegree);
    if (d) request.degree = static_cast<int>(*d);
    out.degree = d ? std::optional<int>(request.degree) : std::nullopt;
  }
  if (const json* v = reader.get("steps")) {
    if (auto s = read_integer(*v, "/steps", errors, kMinSteps, kMaxSteps))
      request.steps = static_cast<int>(*s);
  }
  const json* box = reader.get("bounding_box");
  if (box != nullptr) {
    out.box_valid = read_box(*box, errors, &request.bounding_box);
  } else {
    request.bounding_box = scene.bounds().grown(kDefaultBoxMargin);
    out.default_box = true;
  }
  return out;
}

const json* read_terms_probe_optimizer_engine(const ObjectReader& reader, ErrorList& errors,
                                              PlanRequest& request) {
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
  read_engine(reader.get("engine"), "/engine", errors, shape_known ? &request.probe.shape : nullptr,
              &request.engine);
  return warm_points;
}

}  // namespace mirsplan::api

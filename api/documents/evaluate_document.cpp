// The evaluate request: the cost of a given trajectory (control points
// sampled at `steps`) or of explicit tip positions, without optimisation.
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/bezier.h>

#include "documents/probe_document.h"
#include "documents/request_limits.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"
#include "json/json_writer.h"

namespace mirsplan::api {

namespace {

// A list of min..max points; `what` names them in the message ("control points").
std::vector<Vec3> read_point_list(const json& value, const std::string& pointer, std::size_t min,
                                  std::size_t max, const std::string& what, ErrorList& errors) {
  std::vector<Vec3> points;
  if (!read_array(value, pointer, errors)) return points;
  if (value.size() < min || value.size() > max) {
    errors.add(pointer, std::to_string(value.size()) + " " + what + ", must be " +
                            std::to_string(min) + " to " + std::to_string(max));
  }
  points.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    // The pointer string is built only for a bad point.
    if (std::optional<Vec3> p = vec3_value(value[i])) {
      points.push_back(*p);
    } else {
      read_vec3(value[i], child_pointer(pointer, i), errors);
    }
  }
  return points;
}

}  // namespace

EvaluateRequest parse_evaluate_request(const json& doc, const Scene& scene,
                                       const std::vector<std::string>& extra_fields) {
  (void)scene;  // nothing in the request depends on the scene yet; kept for symmetry with plans
  ErrorList errors;
  ObjectReader reader(
      doc, "", errors,
      {"entry_point", "probe", "engine", "control_points", "steps", "tips", "trace"}, extra_fields);
  EvaluateRequest request;
  if (const json* v = reader.require("entry_point")) {
    if (auto p = read_vec3(*v, "/entry_point", errors)) request.entry_point = *p;
  }

  const json* control_points = reader.get("control_points");
  const json* tips = reader.get("tips");
  if (control_points && tips) {
    errors.add("/tips", "give either \"control_points\" or \"tips\", not both");
  } else if (control_points) {
    // Degree 1..kMaxDegree, as for a plan: d+1 points.
    request.control_points = read_point_list(*control_points, "/control_points", kMinDegree + 1,
                                             kMaxDegree + 1, "control points", errors);
  } else if (tips) {
    request.tips = read_point_list(*tips, "/tips", 1, kMaxTips, "tips", errors);
    request.use_tips = true;
  } else if (reader.valid()) {
    errors.add("", "one of \"control_points\" or \"tips\" is required");
  }
  if (const json* v = reader.get("steps")) {
    if (!control_points) {
      errors.add("/steps", "only allowed with \"control_points\" (tips are evaluated as given)");
    } else if (auto s = read_integer(*v, "/steps", errors, kMinSteps, kMaxSteps)) {
      request.steps = static_cast<int>(*s);
    }
  }

  if (const json* v = reader.get("trace")) {
    if (v->is_boolean()) {
      request.trace = v->get<bool>();
    } else {
      errors.add("/trace", "must be true or false");
    }
  }

  bool shape_known = true;
  if (const json* v = reader.get("probe"))
    shape_known = read_probe(*v, "/probe", errors, &request.probe);
  read_engine(reader.get("engine"), "/engine", errors, shape_known ? &request.probe.shape : nullptr,
              &request.engine);

  errors.throw_if_any();
  return request;
}

json evaluate_request_to_json(const EvaluateRequest& request) {
  json doc = {{"entry_point", vec3_to_json(request.entry_point)},
              {"probe", probe_to_json(request.probe)},
              {"engine", request.engine},
              {"trace", request.trace}};
  if (request.use_tips) {
    doc["tips"] = vec3_list_to_json(request.tips);
  } else {
    doc["control_points"] = vec3_list_to_json(request.control_points);
    doc["steps"] = request.steps;
  }
  return doc;
}

}  // namespace mirsplan::api

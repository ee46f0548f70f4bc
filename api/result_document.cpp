// Plan and evaluate results as JSON; per-object values keyed by object name.
#include <stdexcept>
#include <string>

#include "api/documents.h"
#include "api/json_writer.h"

namespace mirsplan::api {

namespace {

// {"liver": 1.2, ...}. Empty when the core gave no values (nothing was evaluated).
json by_object(const std::vector<double>& values, const Scene& scene) {
  const auto& objects = scene.objects();
  if (!values.empty() && values.size() != objects.size()) {
    // Keying by position would silently attach depths to the wrong organs.
    throw std::invalid_argument("per-object result has " + std::to_string(values.size()) + " values for " +
                                std::to_string(objects.size()) + " scene objects");
  }
  json map = json::object();
  for (std::size_t i = 0; i < values.size(); ++i) map[objects[i].name] = values[i];
  return map;
}

json trace_to_json(const std::vector<TraceSample>& trace, const Scene& scene) {
  json list = json::array();
  for (const TraceSample& sample : trace) {
    json entry = {{"tip", vec3_to_json(sample.tip)},
                  {"pd", sample.pd},
                  {"pd_by_object", by_object(sample.pd_by_object, scene)}};
    if (sample.u) entry["u"] = *sample.u;  // absent for explicit tips
    list.push_back(std::move(entry));
  }
  return list;
}

}  // namespace

json plan_result_to_json(const PlanResult& result, const Scene& scene) {
  json convergence = json::array();
  for (const ConvergencePoint& point : result.convergence) {
    convergence.push_back({{"evaluation", point.evaluation}, {"cost", point.cost}});
  }
  json doc = {{"status", result.status == PlanStatus::cancelled ? "cancelled" : "succeeded"},
          {"timed_out", result.timed_out},
          {"control_points", vec3_list_to_json(result.control_points)},
          {"initial_cost", result.initial_cost},
          {"cost", result.cost},
          {"cost_per_step", result.cost_per_step},
          {"evaluations", result.evaluations},
          {"restarts", result.restarts},
          {"elapsed_ms", result.elapsed_ms},
          {"feasible", result.feasible},
          {"max_penetration_by_object", by_object(result.max_penetration_by_object, scene)},
          {"trace", trace_to_json(result.trace, scene)},
          {"convergence", std::move(convergence)}};
  // With optional terms, the minimised objective J differs from G: report it beside G.
  if (result.terms.any())
    doc["objective"] = {{"safety_margin", result.terms.safety_margin},
                        {"length_weight", result.terms.length_weight},
                        {"initial_value", result.initial_objective},
                        {"value", result.objective},
                        {"path_length", result.path_length}};
  return doc;
}

json evaluate_result_to_json(const EvaluateResult& result, const Scene& scene) {
  return {{"cost", result.cost},
          {"cost_per_step", result.cost_per_step},
          {"feasible", result.feasible},
          {"max_penetration_by_object", by_object(result.max_penetration_by_object, scene)},
          {"trace", trace_to_json(result.trace, scene)}};
}

}  // namespace mirsplan::api

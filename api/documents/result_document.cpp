// Plan and evaluate results as JSON; per-object values keyed by object name.
// A trace sample lists only the objects it penetrates (pd > 0): a pose
// touches a few organs of dozens, and an absent object means 0.
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include <mirsplan/api/documents.h>

#include "documents/by_object.h"
#include "json/json_text_writer.h"
#include "json/json_writer.h"

namespace mirsplan::api {

namespace {

void check_size(const std::vector<double>& values, const Scene& scene) {
  const std::size_t objects = scene.objects().size();
  if (!values.empty() && values.size() != objects) {
    // Keying by position would silently attach depths to the wrong organs.
    throw std::invalid_argument("per-object result has " + std::to_string(values.size()) +
                                " values for " + std::to_string(objects) + " scene objects");
  }
}

}  // namespace

json by_object(const std::vector<double>& values, const Scene& scene, bool sparse) {
  check_size(values, scene);
  const auto& objects = scene.objects();
  json map = json::object();
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!sparse || values[i] > 0.0) map[objects[i].name] = values[i];
  return map;
}

namespace {

json trace_to_json(const std::vector<TraceSample>& trace, const Scene& scene) {
  json list = json::array();
  for (const TraceSample& sample : trace) {
    json entry = {{"tip", vec3_to_json(sample.tip)},
                  {"pd", sample.pd},
                  {"pd_by_object", by_object(sample.pd_by_object, scene, true)}};
    if (sample.u) entry["u"] = *sample.u;  // absent for explicit tips
    list.push_back(std::move(entry));
  }
  return list;
}

// The scene's objects in the order a json object lists them (by name), each
// with its key as dump() quotes it.
struct SortedNames {
  std::vector<std::size_t> order;
  std::vector<std::string> quoted;  // by object index
};

SortedNames sorted_names(const Scene& scene) {
  const auto& objects = scene.objects();
  SortedNames names;
  names.order.resize(objects.size());
  std::iota(names.order.begin(), names.order.end(), std::size_t{0});
  std::sort(names.order.begin(), names.order.end(),
            [&](std::size_t a, std::size_t b) { return objects[a].name < objects[b].name; });
  for (const auto& object : objects) names.quoted.push_back(json(object.name).dump());
  return names;
}

void write_by_object(JsonTextWriter& w, const std::vector<double>& values, const SortedNames& names,
                     bool sparse) {
  w.begin_object();
  if (!values.empty())
    for (std::size_t i : names.order)
      if (!sparse || values[i] > 0.0) {
        w.quoted_key(names.quoted[i]);
        w.number(values[i]);
      }
  w.end_object();
}

void write_vec3(JsonTextWriter& w, const Vec3& p) {
  w.begin_array();
  for (int k = 0; k < 3; ++k) w.number(p[k]);
  w.end_array();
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

std::string evaluate_result_text(const EvaluateResult& result, const Scene& scene, bool with_trace,
                                 int indent) {
  check_size(result.max_penetration_by_object, scene);
  for (const TraceSample& sample : result.trace) check_size(sample.pd_by_object, scene);
  const SortedNames names = sorted_names(scene);
  std::string text;
  // About 100 bytes a sample compact, more indented: one allocation for most answers.
  text.reserve(256 + result.trace.size() * (indent < 0 ? 100 : 160));
  JsonTextWriter w(text, indent);
  // The keys in sorted order, as in every other document.
  w.begin_object();
  w.key("cost");
  w.number(result.cost);
  w.key("cost_per_step");
  w.number(result.cost_per_step);
  w.key("feasible");
  w.boolean(result.feasible);
  w.key("max_penetration_by_object");
  write_by_object(w, result.max_penetration_by_object, names, false);
  if (with_trace) {
    w.key("trace");
    w.begin_array();
    for (const TraceSample& sample : result.trace) {
      w.begin_object();
      w.key("pd");
      w.number(sample.pd);
      w.key("pd_by_object");
      write_by_object(w, sample.pd_by_object, names, true);
      w.key("tip");
      write_vec3(w, sample.tip);
      if (sample.u) {  // absent for explicit tips
        w.key("u");
        w.number(*sample.u);
      }
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
  return text;
}

}  // namespace mirsplan::api

// The fidelity report's request and answer (fidelity.h): the path to
// measure, the true surfaces by object, and the report as JSON.
#include <mirsplan/api/documents.h>
#include <mirsplan/api/fidelity.h>
#include <mirsplan/bezier.h>

#include "documents/plan_settings.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"
#include "json/json_writer.h"

namespace mirsplan::api {
namespace {

// Every control point (the path's hull: model item 7), or every tip, in the box.
void check_path_inside(const EvaluateRequest& request, const Box& box, bool default_box,
                       ErrorList& errors) {
  const std::vector<Vec3>& points = request.use_tips ? request.tips : request.control_points;
  const std::string pointer = request.use_tips ? "/tips" : "/control_points";
  for (std::size_t i = 0; i < points.size(); ++i)
    check_inside(points[i], child_pointer(pointer, i), box, default_box, errors);
}

}  // namespace

json fidelity_counts_to_json(const FidelityCounts& c) {
  return {{"pairs", c.pairs},
          {"phantom", c.phantom},
          {"missed", c.missed},
          {"rate", c.rate()},
          {"max_model_depth", c.max_model_depth},
          {"max_true_depth", c.max_true_depth}};
}

FidelityPath parse_fidelity_path(const json& doc, const Scene& scene,
                                 const std::vector<std::string>& extra_fields) {
  std::vector<std::string> ignored = extra_fields;
  ignored.push_back("bounding_box");
  const EvaluateRequest request = parse_evaluate_request(doc, scene, ignored);
  ErrorList errors;
  Box box = scene.bounds().grown(kDefaultBoxMargin);
  const bool default_box = !doc.contains("bounding_box");
  if (default_box || read_box(doc["bounding_box"], errors, &box))
    check_path_inside(request, box, default_box, errors);
  errors.throw_if_any();
  if (!request.use_tips)
    return fidelity_path_along(request.entry_point, request.probe, request.engine,
                               request.control_points, request.steps);
  FidelityPath path;
  path.entry_point = request.entry_point;
  path.probe = request.probe;
  path.engine = request.engine;
  path.tips = request.tips;
  path.u.assign(path.tips.size(), std::nullopt);
  return path;
}

FidelityPath fidelity_path_along(const Vec3& entry_point, const ProbeSpec& probe,
                                 const std::string& engine, const std::vector<Vec3>& control_points,
                                 int steps) {
  FidelityPath path;
  path.entry_point = entry_point;
  path.probe = probe;
  path.engine = engine;
  for (double u : sample_parameters(steps)) {
    path.tips.push_back(bezier_point(control_points, u));
    path.u.push_back(u);
  }
  return path;
}

FidelityPath fidelity_path_of_plan(const PlanExport& plan, const std::string& engine) {
  FidelityPath path;
  path.entry_point = plan.entry_point;
  path.probe = plan.probe;
  path.engine = engine;
  for (const TraceSample& s : plan.trace) {
    path.tips.push_back(s.tip);
    path.u.push_back(s.u);
  }
  return path;
}

SourceDistances::SourceDistances(const Scene& scene, const std::vector<SourceSurface>& sources)
    : by_object_(scene.objects().size(), nullptr) {
  for (const SourceSurface& source : sources)
    for (std::size_t o = 0; o < scene.objects().size(); ++o)
      if (scene.objects()[o].name == source.name && !by_object_[o]) {
        owned_.push_back(std::make_unique<SurfaceDistance>(source.mesh));
        by_object_[o] = owned_.back().get();
      }
}

std::vector<std::string> SourceDistances::without_source(const Scene& scene) const {
  std::vector<std::string> names;
  for (std::size_t o = 0; o < by_object_.size(); ++o)
    if (!by_object_[o]) names.push_back(scene.objects()[o].name);
  return names;
}

FidelityReport measure_path_fidelity(const Scene& scene, const SourceDistances& sources,
                                     const FidelityPath& path, const FidelityOptions& options) {
  const std::unique_ptr<PenetrationEngine> engine = make_engine(path.engine);
  const CostFunction cost(scene, path.probe, path.entry_point, *engine);
  return measure_fidelity(cost, sources.by_object(), path.tips, path.u, options);
}

json fidelity_report_to_json(const FidelityReport& report, const Scene& scene,
                             const SourceDistances& sources, const FidelityOptions& options) {
  json by_object = json::array();
  for (std::size_t o = 0; o < scene.objects().size(); ++o) {
    json entry = {{"name", scene.objects()[o].name}, {"source", sources.by_object()[o] != nullptr}};
    entry.update(fidelity_counts_to_json(report.by_object[o]));
    by_object.push_back(std::move(entry));
  }
  json trace = json::array();
  for (const FidelityPose& pose : report.poses) {
    json organs = json::array();
    for (const FidelityPair& pair : pose.pairs)
      organs.push_back({{"name", scene.objects()[pair.object].name},
                        {"model_depth", pair.model_depth},
                        {"true_distance", pair.true_distance},
                        {"agreement", agreement_name(pair.agreement)}});
    json sample = {{"tip", vec3_to_json(pose.tip)}, {"organs", std::move(organs)}};
    if (pose.u) sample["u"] = *pose.u;
    trace.push_back(std::move(sample));
  }
  return {{"threshold_mm", options.threshold},
          {"tolerance_mm", options.tolerance},
          {"cutoff_mm", options.cutoff},
          {"poses", report.poses.size()},
          {"totals", fidelity_counts_to_json(report.total)},
          {"by_object", std::move(by_object)},
          {"without_source", sources.without_source(scene)},
          {"trace", std::move(trace)}};
}

}  // namespace mirsplan::api

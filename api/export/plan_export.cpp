// Reading what the exports need of a plan, and choosing the format
// (plan_export.h).
#include <unordered_map>

#include <mirsplan/api/plan_export.h>

#include "json/json_pointer.h"
#include "json/json_reader.h"

namespace mirsplan::api {
namespace {

constexpr ExportFormat kFormats[] = {ExportFormat::slicer, ExportFormat::stl, ExportFormat::csv};

std::vector<Vec3> read_control_points(const json& result, const std::string& pointer,
                                      const PlanRequest& request, ErrorList& errors) {
  std::vector<Vec3> points;
  const std::string at = child_pointer(pointer, "control_points");
  const auto found = result.find("control_points");
  if (found == result.end()) {
    errors.add(at, "required: the result's control points (all degree+1)");
    return points;
  }
  if (!read_array(*found, at, errors)) return points;
  for (std::size_t i = 0; i < found->size(); ++i)
    if (auto p = read_vec3((*found)[i], child_pointer(at, i), errors)) points.push_back(*p);
  if (points.size() != found->size()) return points;
  // The request's ends are the curve's: another request's result would draw
  // its path from the wrong trocar with the wrong probe.
  if (points.size() != static_cast<std::size_t>(request.degree) + 1)
    errors.add(at, std::to_string(points.size()) + " control points, but the request's degree " +
                       std::to_string(request.degree) + " has " +
                       std::to_string(request.degree + 1) + ": the result is of another request");
  else if (points.front() != request.start || points.back() != request.goal)
    errors.add(at,
               "the first and last control points are not the request's start and goal: the "
               "result is of another request");
  return points;
}

void read_depths(const json& value, const std::string& at, const Scene& scene,
                 const std::unordered_map<std::string, std::size_t>& index, ErrorList& errors,
                 TraceSample* sample) {
  sample->pd_by_object.assign(scene.objects().size(), 0.0);
  if (!value.is_object()) return errors.add(at, "must be an object: depths by object name");
  for (const auto& [name, depth] : value.items()) {
    const auto object = index.find(name);
    if (object == index.end()) {
      errors.add(child_pointer(at, name),
                 "the scene has no object of this name: the result is of another scene");
      continue;
    }
    if (auto d = read_number(depth, child_pointer(at, name), errors, at_least(0.0)))
      sample->pd_by_object[object->second] = *d;
  }
}

std::vector<TraceSample> read_trace(const json& result, const std::string& pointer,
                                    const Scene& scene, ErrorList& errors) {
  std::vector<TraceSample> trace;
  const std::string at = child_pointer(pointer, "trace");
  const auto found = result.find("trace");
  if (found == result.end()) {
    errors.add(at, "required: the result's trace (its sampled poses)");
    return trace;
  }
  if (!read_array(*found, at, errors)) return trace;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < scene.objects().size(); ++i) index[scene.objects()[i].name] = i;
  for (std::size_t i = 0; i < found->size(); ++i) {
    ObjectReader reader((*found)[i], child_pointer(at, i), errors,
                        {"tip", "u", "pd", "pd_by_object"});
    TraceSample sample;
    if (const json* tip = reader.require("tip"))
      sample.tip = read_vec3(*tip, reader.pointer_to("tip"), errors).value_or(Vec3::Zero());
    if (const json* u = reader.get("u")) sample.u = read_number(*u, reader.pointer_to("u"), errors);
    if (const json* pd = reader.require("pd"))
      sample.pd = read_number(*pd, reader.pointer_to("pd"), errors).value_or(0.0);
    if (const json* depths = reader.require("pd_by_object"))
      read_depths(*depths, reader.pointer_to("pd_by_object"), scene, index, errors, &sample);
    trace.push_back(std::move(sample));
  }
  return trace;
}

}  // namespace

std::optional<ExportFormat> parse_export_format(const std::string& name) {
  for (ExportFormat format : kFormats)
    if (name == export_format_name(format)) return format;
  return std::nullopt;
}

const char* export_format_name(ExportFormat format) {
  switch (format) {
    case ExportFormat::slicer:
      return "slicer";
    case ExportFormat::stl:
      return "stl";
    case ExportFormat::csv:
      return "csv";
  }
  return "slicer";
}

std::string export_format_names() {
  std::string names;
  for (ExportFormat format : kFormats)
    names += (names.empty() ? "" : ", ") + std::string(export_format_name(format));
  return names;
}

PlanExport read_plan_export(const std::string& name, const PlanRequest& request, const json& result,
                            const Scene& scene, const std::string& pointer) {
  ErrorList errors;
  PlanExport plan;
  plan.name = name;
  plan.entry_point = request.entry_point;
  plan.probe = request.probe;
  if (!result.is_object()) {
    errors.add(pointer, "must be an object: a plan's result document");
    errors.throw_if_any();
  }
  plan.control_points = read_control_points(result, pointer, request, errors);
  plan.trace = read_trace(result, pointer, scene, errors);
  errors.throw_if_any();
  return plan;
}

std::string export_coordinate_system(const Scene& scene) {
  return scene.coordinate_system().empty() ? "LPS" : scene.coordinate_system();
}

ExportedFile export_plan(const PlanExport& plan, const Scene& scene, ExportFormat format) {
  switch (format) {
    case ExportFormat::slicer:
      // Indented, as 3D Slicer writes its own .mrk.json.
      return {slicer_markups(plan, scene).dump(2), "application/json", ".mrk.json"};
    case ExportFormat::stl:
      return {swept_volume_stl(plan, scene), "model/stl", ".stl"};
    case ExportFormat::csv:
      return {trace_csv(plan, scene), "text/csv; charset=utf-8", ".csv"};
  }
  return {};
}

}  // namespace mirsplan::api

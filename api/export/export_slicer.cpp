// The 3D Slicer markups file of a plan (plan_export.h): Slicer's own JSON
// format, valid against its published schema (tests/support/slicer/).
#include <string>

#include <mirsplan/api/plan_export.h>

#include "json/json_writer.h"

namespace mirsplan::api {
namespace {

// The schema 3D Slicer writes into its own files (vtkMRMLMarkupsJsonStorageNode).
constexpr const char* kSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";

json control_point(std::size_t index, const std::string& label, const std::string& description,
                   const Vec3& position) {
  return {{"id", std::to_string(index + 1)},
          {"label", label},
          {"description", description},
          {"associatedNodeID", ""},
          {"position", vec3_to_json(position)},
          {"selected", true},
          {"locked", true},
          {"visibility", true},
          {"positionStatus", "defined"}};
}

json markup(const char* type, const std::string& name, const std::string& frame, json points,
            json display) {
  const std::size_t count = points.size();
  return {{"type", type},
          {"name", name},
          {"coordinateSystem", frame},
          {"coordinateUnits", "mm"},
          {"locked", true},
          {"fixedNumberOfControlPoints", true},
          {"labelFormat", "%N-%d"},
          {"lastUsedControlPointNumber", count},
          {"controlPoints", std::move(points)},
          {"display", std::move(display)}};
}

std::string number_text(double value) { return json(value).dump(); }

json tip_path(const PlanExport& plan, const std::string& frame) {
  json points = json::array();
  for (std::size_t i = 0; i < plan.trace.size(); ++i) {
    const TraceSample& sample = plan.trace[i];
    std::string description = "tip of pose " + std::to_string(i);
    if (sample.u) description += " at u = " + number_text(*sample.u);
    description += "; penetration depth (stiffness-weighted sum) " + number_text(sample.pd) + " mm";
    points.push_back(control_point(i, "T" + std::to_string(i), description, sample.tip));
  }
  return markup("Curve", plan.name + " tip path", frame, std::move(points),
                {{"visibility", true},
                 {"color", {1.0, 0.85, 0.1}},
                 {"selectedColor", {1.0, 0.5, 0.1}},
                 {"pointLabelsVisibility", false},
                 {"glyphScale", 1.0}});
}

json entry_point(const PlanExport& plan, const std::string& frame) {
  json points = json::array();
  points.push_back(control_point(
      0, "entry_point", "the trocar: the probe passes through it in every pose", plan.entry_point));
  return markup("Fiducial", plan.name + " entry point", frame, std::move(points),
                {{"visibility", true},
                 {"color", {0.1, 0.6, 1.0}},
                 {"selectedColor", {0.1, 0.6, 1.0}},
                 {"pointLabelsVisibility", true}});
}

}  // namespace

json slicer_markups(const PlanExport& plan, const Scene& scene) {
  const std::string frame = export_coordinate_system(scene);
  json about = {{"plan", plan.name},
                {"coordinate_system",
                 scene.coordinate_system().empty() ? "unknown" : scene.coordinate_system()}};
  if (scene.coordinate_system().empty())
    about["note"] =
        "the scene records no coordinate_system: its coordinates are written unchanged and "
        "labelled LPS, 3D Slicer's default; check them against the images before use";
  // Slicer reads "@schema" and "markups" and ignores other top-level fields
  // (the schema allows them): "mirsplan" says where the file came from.
  return {{"@schema", kSchema},
          {"markups", {tip_path(plan, frame), entry_point(plan, frame)}},
          {"mirsplan", std::move(about)}};
}

}  // namespace mirsplan::api

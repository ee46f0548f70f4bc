// The fidelity report on the wire (issue 28, item 4; docs/fidelity.md):
// how far the convex model is from the source surfaces along a path. The
// import keeps each organ's surface (SourceSurface, in the scene's LPS mm);
// `mirsplan fidelity` reads them again from the manifest, the server keeps
// them with the imported scene (source_surfaces_text) for
// POST /v1/scenes/{id}/fidelity and GET /v1/scenes/{id}/sources.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/api/plan_export.h>
#include <mirsplan/api/scene_import.h>
#include <mirsplan/fidelity.h>
#include <mirsplan/mesh.h>
#include <mirsplan/scene.h>

namespace mirsplan::api {

using json = nlohmann::json;

// Stored form (text, so that every store keeps it as it keeps JSON): a
// header line, then base64 of the vertices (float64) and triangles (int32).
std::string source_surfaces_text(const std::vector<SourceSurface>& sources);
// Throws std::runtime_error when the text is not what source_surfaces_text wrote.
std::vector<SourceSurface> parse_source_surfaces_text(const std::string& text);
// GET /v1/scenes/{id}/sources: {"objects": [{"name", "vertices": [x, y, z, ...],
// "triangles": [i, j, k, ...]}]}, flat arrays as the geometry route's.
std::string source_surfaces_json_text(const std::vector<SourceSurface>& sources);

// The poses to measure: a plan's trace, or a path as the request gives it.
struct FidelityPath {
  Vec3 entry_point = Vec3::Zero();
  ProbeSpec probe;
  std::string engine = kDefaultEngine;
  std::vector<Vec3> tips;
  std::vector<std::optional<double>> u;  // per tip, absent for explicit tips
};

// A path document: the evaluate request's fields (entry_point, probe,
// engine, control_points with steps, or tips) and an optional bounding_box
// (min, max) that every control point, or every tip, must lie in, as a
// plan's do. ValidationError at each bad field's pointer. `extra_fields`
// are allowed and ignored (the server's "plan_id").
FidelityPath parse_fidelity_path(const json& doc, const Scene& scene,
                                 const std::vector<std::string>& extra_fields = {});
// A finished plan's poses: its trace (read_plan_export) with its request's engine.
FidelityPath fidelity_path_of_plan(const PlanExport& plan, const std::string& engine);
// The curve through `control_points` (all degree+1) sampled at `steps` poses.
FidelityPath fidelity_path_along(const Vec3& entry_point, const ProbeSpec& probe,
                                 const std::string& engine, const std::vector<Vec3>& control_points,
                                 int steps);

// The true surfaces by scene object: an object the sources do not name has none.
class SourceDistances {
 public:
  SourceDistances(const Scene& scene, const std::vector<SourceSurface>& sources);
  const std::vector<const SurfaceDistance*>& by_object() const { return by_object_; }
  std::vector<std::string> without_source(const Scene& scene) const;
  bool empty() const { return owned_.empty(); }

 private:
  std::vector<std::unique_ptr<SurfaceDistance>> owned_;
  std::vector<const SurfaceDistance*> by_object_;
};

FidelityReport measure_path_fidelity(const Scene& scene, const SourceDistances& sources,
                                     const FidelityPath& path, const FidelityOptions& options = {});

// {"threshold_mm", "tolerance_mm", "cutoff_mm", "poses", "totals": counts,
//  "by_object": [{"name", "source", counts...}], "without_source": [names],
//  "trace": [{"u"?, "tip", "organs": [{"name", "model_depth", "true_distance",
//  "agreement"}]}]} with counts = {"pairs", "phantom", "missed", "rate",
//  "max_model_depth", "max_true_depth"}.
json fidelity_report_to_json(const FidelityReport& report, const Scene& scene,
                             const SourceDistances& sources, const FidelityOptions& options);
// The counts above: {"pairs", "phantom", "missed", "rate", "max_model_depth", "max_true_depth"}.
json fidelity_counts_to_json(const FidelityCounts& counts);

}  // namespace mirsplan::api

// A finished plan as files other tools open (issue 27, item 7; docs/export.md):
// a 3D Slicer markups file (the sampled tip path as a Curve, the entry point
// as a Fiducial), an STL of the probe's swept volume, and a CSV of the trace.
// The server's GET /v1/plans/{id}/export and `mirsplan export` both write
// them with this code, so the two give the same bytes for the same plan.
//
// Coordinates are never converted: every file is in the scene's own
// coordinates, labelled with the scene's coordinate_system. A scene that does
// not record one (unknown) is written as it is and labelled LPS, 3D Slicer's
// default and the frame of every imported scene; the markups file says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/cost.h>
#include <mirsplan/planner.h>
#include <mirsplan/scene.h>

namespace mirsplan::api {

using json = nlohmann::json;

enum class ExportFormat { slicer, stl, csv };

// "slicer", "stl" or "csv"; nullopt for anything else.
std::optional<ExportFormat> parse_export_format(const std::string& name);
const char* export_format_name(ExportFormat format);
// "slicer, stl, csv", for messages.
std::string export_format_names();

// What the exports read of a plan.
struct PlanExport {
  std::string name;  // names the markups and the file: the plan id, or the result file's stem
  Vec3 entry_point = Vec3::Zero();
  ProbeSpec probe;
  std::vector<Vec3> control_points;  // all degree+1
  std::vector<TraceSample> trace;    // pd_by_object: one value per scene object
};

// The plan's request (as run, or as given to `mirsplan plan`; parsed) and its
// result document (plan_result_to_json, from GET /v1/plans/{id} or `mirsplan
// plan --out`), for `scene`. Fields the exports do not read are ignored; a
// missing or malformed control_points or trace, or a trace naming an object
// the scene does not have (the result is of another scene), is a
// ValidationError at its pointer, each prefixed with `pointer` ("/result").
PlanExport read_plan_export(const std::string& name, const PlanRequest& request, const json& result,
                            const Scene& scene, const std::string& pointer = "");

// The frame an export's coordinates are labelled with: the scene's
// coordinate_system, or "LPS" when it is unknown.
std::string export_coordinate_system(const Scene& scene);

struct ExportedFile {
  std::string content;
  std::string media_type;  // application/json, model/stl, text/csv; charset=utf-8
  std::string suffix;      // ".mrk.json", ".stl", ".csv"
};
ExportedFile export_plan(const PlanExport& plan, const Scene& scene, ExportFormat format);

// The formats one by one.
// 3D Slicer's markups file (schema markups-schema-v1.0.3.json): a Curve
// through every trace tip, in order, and a Fiducial at the entry point.
json slicer_markups(const PlanExport& plan, const Scene& scene);
// Binary STL of path_swept_volume() (swept_volume.h), float coordinates,
// outward facet normals, the header noting SPACE=LPS or SPACE=RAS (3D
// Slicer's convention) when the scene's frame is known.
std::string swept_volume_stl(const PlanExport& plan, const Scene& scene);
// Its triangles, about: 12 MB of STL. A long, wide sweep is meshed coarser
// than a fifth of the probe's radius (a cholecystectomy plan whose tip runs
// 460 mm up to 190 mm from the trocar, at 1 mm) rather than written in a
// file of 50 MB, which took 20 s.
constexpr double kStlMaxTriangles = 250000;
// u,tip_x,tip_y,tip_z,pd_<object>... (RFC 4180, CRLF): one row a trace
// sample, each object's unweighted depth in mm (0 where the result lists
// none), numbers in their shortest round-trip form.
std::string trace_csv(const PlanExport& plan, const Scene& scene);

}  // namespace mirsplan::api

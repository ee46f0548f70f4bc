// The port search request (issue 14) and its answer. The request carries the
// target, the candidate trocar positions (points, or a surface sampled here
// with core's sample_surface), the rules that reject candidates, and the plan
// settings, read as a plan request reads them.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/surface_sampling.h>

#include "documents/by_object.h"
#include "documents/plan_settings.h"
#include "documents/request_limits.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"
#include "json/json_writer.h"
#include "json/message_text.h"

namespace mirsplan::api {

namespace {

// A list of [x, y, z]; errors at each bad point. Empty on any error.
std::vector<Vec3> read_points(const json& value, const std::string& pointer, ErrorList& errors,
                              std::size_t max_count, const char* what) {
  if (!read_array(value, pointer, errors)) return {};
  if (value.empty() || value.size() > max_count) {
    errors.add(pointer, std::to_string(value.size()) + " " + what + ", must be 1 to " +
                            std::to_string(max_count));
    return {};
  }
  std::vector<Vec3> points;
  points.reserve(value.size());
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (auto p = vec3_value(value[i])) {
      points.push_back(*p);
    } else {
      ok = false;
      (void)read_vec3(value[i], child_pointer(pointer, i), errors);
    }
  }
  return ok ? points : std::vector<Vec3>{};
}

// {"vertices": [[x, y, z], ...], "triangles": [[i, j, k], ...]}.
std::optional<TriangleMesh> read_surface(const json& value, const std::string& pointer,
                                         ErrorList& errors) {
  ObjectReader reader(value, pointer, errors, {"vertices", "triangles"});
  TriangleMesh mesh;
  const std::size_t before = errors.count();
  if (const json* v = reader.require("vertices"))
    mesh.vertices =
        read_points(*v, reader.pointer_to("vertices"), errors, kMaxSurfaceVertices, "vertices");
  const json* t = reader.require("triangles");
  if (t && read_array(*t, reader.pointer_to("triangles"), errors)) {
    const std::string list = reader.pointer_to("triangles");
    if (t->empty() || t->size() > kMaxSurfaceTriangles) {
      errors.add(list, std::to_string(t->size()) + " triangles, must be 1 to " +
                           std::to_string(kMaxSurfaceTriangles));
    } else {
      const auto vertices = static_cast<long long>(mesh.vertices.size());
      mesh.triangles.reserve(t->size());
      for (std::size_t i = 0; i < t->size() && errors.count() < ErrorList::kMaxListed; ++i) {
        const json& tri = (*t)[i];
        const std::string at = child_pointer(list, i);
        if (!tri.is_array() || tri.size() != 3) {
          errors.add(at, "must be [i, j, k], three vertex indices");
          continue;
        }
        std::array<int, 3> ids{};
        for (int k = 0; k < 3; ++k) {
          // Against the vertex count once the vertices read; else any index.
          const long long top = vertices > 0 ? vertices - 1 : (1LL << 31) - 1;
          if (auto id = read_integer(tri[k], child_pointer(at, k), errors, 0, top))
            ids[k] = static_cast<int>(*id);
        }
        mesh.triangles.push_back(ids);
      }
    }
  }
  if (errors.count() != before) return std::nullopt;
  return mesh;
}

// A normal is a direction: [0, 0, 0] has none, and any other length is
// scaled to 1.
void normalise_normals(std::vector<Vec3>& normals, const ObjectReader& reader, ErrorList& errors) {
  for (std::size_t i = 0; i < normals.size(); ++i) {
    // stableNorm: no overflow for [1e200, 0, 0], no underflow for [1e-200, 0, 0].
    if (!(normals[i].stableNorm() > 0.0)) {
      errors.add(child_pointer(reader.pointer_to("normals"), i), "must not be [0, 0, 0]");
    } else if (std::abs(normals[i].squaredNorm() - 1.0) >
               8 * std::numeric_limits<double>::epsilon()) {
      // A unit normal is kept as given, so that a request written back by
      // port_search_request_to_json reads as the same request, bit for bit.
      normals[i].stableNormalize();
    }
  }
}

// "normals", one for each of the `point_count` points (0 when the points did
// not read, so that their errors are not repeated as a count mismatch).
std::vector<Vec3> read_normals(const json& value, const ObjectReader& reader,
                               std::size_t point_count, ErrorList& errors) {
  std::vector<Vec3> normals =
      read_points(value, reader.pointer_to("normals"), errors, kMaxPortCandidates, "normals");
  if (point_count != 0 && !normals.empty() && normals.size() != point_count) {
    errors.add(reader.pointer_to("normals"), std::to_string(normals.size()) + " normals for " +
                                                 std::to_string(point_count) + " points");
    normals.clear();
  }
  normalise_normals(normals, reader, errors);
  return normals;
}

// {"points": [...], "normals": [...]}: the candidates as given. The fields
// that shape a surface's sampling are errors here rather than ignored.
std::vector<PortCandidate> read_point_candidates(const ObjectReader& reader, const json& points,
                                                 ErrorList& errors) {
  for (const char* name : {"spacing", "near", "radius"}) {
    if (reader.get(name))
      errors.add(reader.pointer_to(name), "belongs to a \"surface\", not to \"points\"");
  }
  const std::vector<Vec3> entries =
      read_points(points, reader.pointer_to("points"), errors, kMaxPortCandidates, "points");
  std::vector<Vec3> normals;
  if (const json* n = reader.get("normals"))
    normals = read_normals(*n, reader, entries.size(), errors);
  std::vector<PortCandidate> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    PortCandidate c{entries[i], std::nullopt};
    if (i < normals.size()) c.normal = normals[i];
    out.push_back(c);
  }
  return out;
}

// How a surface is sampled: one point per `spacing` mm, within `region` when
// given. Not valid when a field is bad or "near" and "radius" are not a pair.
struct SamplingOptions {
  double spacing = kDefaultPortSpacing;
  std::optional<SamplingRegion> region;
  bool valid = true;
};

// "spacing", and "near" with "radius": the region is a sphere, so each of the
// two needs the other.
SamplingOptions read_sampling_options(const ObjectReader& reader, ErrorList& errors) {
  SamplingOptions options;
  if (const json* v = reader.get("spacing")) {
    const auto s = read_number(*v, reader.pointer_to("spacing"), errors, at_least(kMinPortSpacing));
    options.valid = s.has_value();
    if (s) options.spacing = *s;
  }
  std::optional<Vec3> near;
  std::optional<double> radius;
  if (const json* v = reader.get("near")) near = read_vec3(*v, reader.pointer_to("near"), errors);
  if (const json* v = reader.get("radius"))
    radius = read_number(*v, reader.pointer_to("radius"), errors, greater_than(0.0));
  if (reader.get("near") && !reader.get("radius"))
    errors.add(reader.pointer_to("near"),
               "needs \"radius\" (mm): the region is the sphere around it");
  if (reader.get("radius") && !reader.get("near"))
    errors.add(reader.pointer_to("radius"), "needs \"near\", the centre of the region");
  if ((reader.get("near") && (!near || !radius)) || (reader.get("radius") && !near))
    options.valid = false;
  else if (near)
    options.region = SamplingRegion{*near, *radius};
  return options;
}

// The surface's sample points, with its normals, as the candidates. None is
// an error at the candidates; more than a search takes is one at the spacing,
// the field that decides how many there are.
std::vector<PortCandidate> sample_candidates(const TriangleMesh& mesh,
                                             const SamplingOptions& options,
                                             const ObjectReader& reader, ErrorList& errors) {
  std::vector<PortCandidate> out;
  for (const SurfacePoint& p : sample_surface(mesh, options.spacing, options.region)) {
    out.push_back({p.point, p.normal});
  }
  const std::optional<SamplingRegion>& region = options.region;
  if (out.empty()) {
    errors.add(reader.pointer(),
               region ? "the surface has no point within radius " + format_number(region->radius) +
                            " mm of near " + format_vec3(region->center)
                      : std::string("the surface has no triangle of non-zero area"));
  } else if (out.size() > kMaxPortCandidates) {
    errors.add(reader.pointer_to("spacing"), "gives " + std::to_string(out.size()) +
                                                 " candidates, more than " +
                                                 std::to_string(kMaxPortCandidates) +
                                                 ": take a larger spacing or a smaller radius");
    out.clear();
  }
  return out;
}

// {"surface": {...}, "spacing": 10, "near": [...], "radius": 150}: candidates
// sampled on the surface. Nothing is sampled unless every field read.
std::vector<PortCandidate> read_surface_candidates(const ObjectReader& reader, const json& surface,
                                                   ErrorList& errors) {
  if (reader.get("normals"))
    errors.add(reader.pointer_to("normals"),
               "belongs to \"points\"; a surface's normals come from its triangles");
  const auto mesh = read_surface(surface, reader.pointer_to("surface"), errors);
  const SamplingOptions options = read_sampling_options(reader, errors);
  if (!mesh || !options.valid) return {};
  return sample_candidates(*mesh, options, reader, errors);
}

// The candidates: {"points": [...], "normals": [...]} or {"surface": {...},
// "spacing": 10, "near": [...], "radius": 150}.
std::vector<PortCandidate> read_candidates(const json& value, ErrorList& errors) {
  ObjectReader reader(value, "/candidates", errors,
                      {"points", "normals", "surface", "spacing", "near", "radius"});
  if (!reader.valid()) return {};
  const json* points = reader.get("points");
  const json* surface = reader.get("surface");
  if ((points != nullptr) == (surface != nullptr)) {
    errors.add(reader.pointer(), "must have either \"points\" or \"surface\"");
    return {};
  }
  return points ? read_point_candidates(reader, *points, errors)
                : read_surface_candidates(reader, *surface, errors);
}

json candidate_to_json(const PortCandidateResult& c, const std::optional<Vec3>& normal) {
  json j = {{"entry_point", vec3_to_json(c.entry_point)},
            {"outcome", port_outcome_name(c.outcome)},
            {"length", c.length}};
  if (normal) j["normal"] = vec3_to_json(*normal);
  if (c.angle) j["angle"] = *c.angle;
  if (c.lower_bound) j["lower_bound"] = *c.lower_bound;
  if (c.outcome == PortOutcome::planned) {
    j["cost"] = *c.cost;
    j["objective"] = *c.objective;
    j["feasible"] = c.feasible;
  }
  return j;
}

}  // namespace

PortSearchRequest parse_port_search_request(const json& doc, const Scene& scene,
                                            const std::vector<std::string>& extra_fields) {
  ErrorList errors;
  std::vector<std::string> fields = {"goal",       "candidates", "start_depth", "max_angle",
                                     "max_length", "top",        "prune"};
  fields.insert(fields.end(), plan_setting_fields().begin(), plan_setting_fields().end());
  ObjectReader reader(doc, "", errors, fields, extra_fields);
  PortSearchRequest request;
  std::optional<Vec3> goal;
  if (const json* v = reader.require("goal")) goal = read_vec3(*v, "/goal", errors);
  if (goal) request.goal = *goal;
  if (const json* v = reader.require("candidates"))
    request.candidates = read_candidates(*v, errors);
  if (const json* v = reader.get("start_depth")) {
    if (auto d = read_number(*v, "/start_depth", errors, at_least(0.0))) request.start_depth = *d;
  }
  if (const json* v = reader.get("max_angle")) {
    NumberLimits limits = at_least(0.0);
    limits.max = 180.0;
    if (auto a = read_number(*v, "/max_angle", errors, limits)) request.max_angle = *a;
  }
  if (const json* v = reader.get("max_length")) {
    if (auto l = read_number(*v, "/max_length", errors, greater_than(0.0))) request.max_length = *l;
  }
  if (const json* v = reader.get("top")) {
    if (auto t = read_integer(*v, "/top", errors, 1, kMaxPortsReturned))
      request.top = static_cast<int>(*t);
  }
  if (const json* v = reader.get("prune")) {
    if (v->is_boolean()) {
      request.prune = v->get<bool>();
    } else {
      errors.add("/prune", "must be true or false");
    }
  }
  const TrajectoryAndBox read = read_trajectory_and_box(reader, scene, errors, request.plan);
  if (read.box_valid)
    check_inside(goal, "/goal", request.plan.bounding_box, read.default_box, errors);
  if (read_terms_probe_optimizer_engine(reader, errors, request.plan)) {
    errors.add("/optimizer/initial",
               "a port search plans each port from its own start: give \"random\" or \"straight\"");
  }
  request.plan.goal = request.goal;
  errors.throw_if_any();
  return request;
}

json port_search_request_to_json(const PortSearchRequest& request) {
  json doc = plan_request_to_json(request.plan);
  doc.erase("entry_point");  // per candidate
  doc.erase("start");
  std::vector<Vec3> points, normals;
  for (const PortCandidate& c : request.candidates) {
    points.push_back(c.entry_point);
    if (c.normal) normals.push_back(*c.normal);
  }
  json candidates = {{"points", vec3_list_to_json(points)}};
  // Normals come for every candidate or for none (parse_port_search_request).
  if (!normals.empty()) candidates["normals"] = vec3_list_to_json(normals);
  doc["goal"] = vec3_to_json(request.goal);
  doc["candidates"] = std::move(candidates);
  doc["start_depth"] = request.start_depth;
  doc["max_angle"] = request.max_angle;
  doc["max_length"] = request.max_length;
  doc["top"] = request.top;
  doc["prune"] = request.prune;
  return doc;
}

json port_search_result_to_json(const PortSearchResult& result, const PortSearchRequest& request,
                                const Scene& scene) {
  json ports = json::array();
  for (std::size_t k = 0; k < result.top.size(); ++k) {
    const RankedPort& port = result.top[k];
    const PortCandidateResult& c = result.candidates[port.candidate];
    const PlanResult& plan = port.plan;
    json j = {{"rank", k + 1},
              {"candidate", port.candidate},
              {"entry_point", vec3_to_json(c.entry_point)},
              {"start", vec3_to_json(c.start)},
              {"length", c.length},
              {"cost", plan.cost},
              {"cost_per_step", plan.cost_per_step},
              {"objective", plan.objective},
              {"feasible", plan.feasible},
              {"max_penetration_by_object", by_object(plan.max_penetration_by_object, scene)},
              {"control_points", vec3_list_to_json(plan.control_points)},
              {"evaluations", plan.evaluations},
              // The plain plan request whose plan this is, bit for bit.
              {"plan_request", plan_request_to_json(port_plan_request(request, c.entry_point))}};
    if (c.angle) j["angle"] = *c.angle;
    ports.push_back(std::move(j));
  }
  json candidates = json::array();
  for (std::size_t i = 0; i < result.candidates.size(); ++i)
    candidates.push_back(candidate_to_json(result.candidates[i], request.candidates[i].normal));
  return {{"status", result.status == PlanStatus::cancelled ? "cancelled" : "succeeded"},
          {"goal", vec3_to_json(request.goal)},
          {"counts",
           {{"candidates", result.candidates.size()},
            {"planned", result.planned},
            {"pruned", result.pruned},
            {"cancelled", result.cancelled},
            {"rejected",
             {{"angle", result.rejected_angle},
              {"length", result.rejected_length},
              {"too_close", result.rejected_too_close},
              {"box", result.rejected_box}}}}},
          {"ports", std::move(ports)},
          {"candidates", std::move(candidates)},
          {"elapsed_ms", result.elapsed_ms}};
}

}  // namespace mirsplan::api

// GET /v1/scenes/{id}/geometry: the hulls the planner uses, as triangle
// meshes a browser can hand to the GPU as they are (flat arrays).
#include <mirsplan/api/resources.h>

#include "json/json_text_writer.h"

namespace mirsplan::api {
namespace {

void write_vec3(JsonTextWriter& w, const Vec3& v) {
  w.begin_array();
  for (int k = 0; k < 3; ++k) w.number(v[k]);
  w.end_array();
}

void write_flat(JsonTextWriter& w, const std::vector<Vec3>& points) {
  w.begin_array();
  for (const Vec3& p : points)
    for (int k = 0; k < 3; ++k) w.number(p[k]);
  w.end_array();
}

void write_part(JsonTextWriter& w, const Part& part, const PartSpec* spec) {
  const ConvexHull& hull = part.hull;
  w.begin_object();
  if (spec) {
    w.key("points");
    write_flat(w, spec->points);
  }
  w.key("triangles");
  w.begin_array();
  for (const HullFacet& f : hull.facets())
    for (int k = 0; k < 3; ++k) w.integer(f.vertices[k]);
  w.end_array();
  w.key("vertices");
  write_flat(w, hull.vertices());
  w.end_object();
}

}  // namespace

std::string scene_geometry_text(const std::string& id, const Scene& scene, const SceneSpec* spec) {
  std::string out;
  JsonTextWriter w(out, -1);
  w.begin_object();
  w.key("bounds");
  w.begin_object();
  w.key("max");
  write_vec3(w, scene.bounds().max);
  w.key("min");
  write_vec3(w, scene.bounds().min);
  w.end_object();
  w.key("objects");
  w.begin_array();
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    const Object& object = scene.objects()[i];
    w.begin_object();
    w.key("max_penetration");
    if (object.max_penetration)
      w.number(*object.max_penetration);
    else
      w.null();
    w.key("name");
    w.string(object.name);
    w.key("parts");
    w.begin_array();
    for (std::size_t j = 0; j < object.parts.size(); ++j)
      write_part(w, object.parts[j], spec ? &spec->objects[i].parts[j] : nullptr);
    w.end_array();
    w.key("stiffness");
    w.number(object.stiffness);
    w.end_object();
  }
  w.end_array();
  w.key("scene_id");
  w.string(id);
  w.end_object();
  return out;
}

}  // namespace mirsplan::api

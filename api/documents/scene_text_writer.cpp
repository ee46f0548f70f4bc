// scene_text: the stored form of a scene document, written without a tree.
#include <mirsplan/api/documents.h>

#include "json/json_text_writer.h"

namespace mirsplan::api {

std::string scene_text(const SceneSpec& spec) {
  std::size_t points = 0;
  for (const ObjectSpec& object : spec.objects)
    for (const PartSpec& part : object.parts) points += part.points.size();
  std::string out;
  out.reserve(64 + 32 * points);  // "[-123.45,67.89,-0.12]," is about 22
  JsonTextWriter w(out, -1);
  // The keys in nlohmann's (sorted) order, as scene_to_json's dump() has them.
  w.begin_object();
  if (!spec.coordinate_system.empty()) w.key("coordinate_system"), w.string(spec.coordinate_system);
  if (!spec.name.empty()) w.key("name"), w.string(spec.name);
  w.key("objects");
  w.begin_array();
  for (const ObjectSpec& object : spec.objects) {
    w.begin_object();
    if (object.max_penetration) w.key("max_penetration"), w.number(*object.max_penetration);
    w.key("name");
    w.string(object.name);
    w.key("parts");
    w.begin_array();
    for (const PartSpec& part : object.parts) {
      w.begin_object();
      w.key("points");
      w.begin_array();
      for (const Vec3& p : part.points) {
        w.begin_array();
        w.number(p.x()), w.number(p.y()), w.number(p.z());
        w.end_array();
      }
      w.end_array();
      w.end_object();
    }
    w.end_array();
    w.key("stiffness");
    w.number(object.stiffness);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return out;
}

}  // namespace mirsplan::api

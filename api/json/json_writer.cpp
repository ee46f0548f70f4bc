#include "json/json_writer.h"

namespace mirsplan::api {

nlohmann::json vec3_to_json(const Vec3& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); }

nlohmann::json vec3_list_to_json(const std::vector<Vec3>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const Vec3& p : points) list.push_back(vec3_to_json(p));
  return list;
}

}  // namespace mirsplan::api

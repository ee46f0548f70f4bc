// Core values as JSON: a point is [x, y, z].
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/geometry.h>

namespace mirsplan::api {

nlohmann::json vec3_to_json(const Vec3& p);
nlohmann::json vec3_list_to_json(const std::vector<Vec3>& points);

}  // namespace mirsplan::api

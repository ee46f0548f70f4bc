// A scene's "coordinate_system" (docs/model.md, "The scene's coordinate
// system"): the patient frame its coordinates are in, "LPS" or "RAS" (the two
// 3D Slicer knows). Absent means unknown; nothing is converted either way.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "json/error_list.h"

namespace mirsplan::api {

bool is_scene_coordinate_system(std::string_view code);
// The value, or "" with an error at /coordinate_system.
std::string read_scene_coordinate_system(const nlohmann::json& value, ErrorList& errors);

}  // namespace mirsplan::api

// --max-scene-points: the surface points a scene may bring in all. Checked
// after parsing and before the hulls are built, so that one upload cannot
// make the server build (and keep) an arbitrarily large scene.
#pragma once

#include <cstddef>
#include <string>

#include <mirsplan/scene.h>

namespace mirsplan::server {

std::size_t scene_points(const SceneSpec& spec);
// Throws api::ValidationError at `pointer`, naming the count and the limit.
void check_scene_points(const SceneSpec& spec, std::size_t max_points, const std::string& pointer);

}  // namespace mirsplan::server

#include "server/scenes/scene_limits.h"

#include <mirsplan/api/errors.h>

namespace mirsplan::server {

std::size_t scene_points(const SceneSpec& spec) {
  std::size_t n = 0;
  for (const ObjectSpec& o : spec.objects)
    for (const PartSpec& p : o.parts) n += p.points.size();
  return n;
}

void check_scene_points(const SceneSpec& spec, std::size_t max_points, const std::string& pointer) {
  const std::size_t n = scene_points(spec);
  if (n <= max_points) return;
  throw api::ValidationError(std::vector<api::FieldError>{
      {pointer, "the scene has " + std::to_string(n) +
                    " surface points; this server takes at most " + std::to_string(max_points) +
                    " (--max-scene-points)"}});
}

}  // namespace mirsplan::server

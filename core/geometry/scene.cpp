#include <cmath>

#include <mirsplan/scene.h>

namespace mirsplan {

SceneError::SceneError(int object_index, int part_index, const std::string& message)
    : std::runtime_error("object " + std::to_string(object_index) +
                         (part_index >= 0 ? ", part " + std::to_string(part_index) : "") + ": " +
                         message),
      object_index_(object_index),
      part_index_(part_index),
      detail_(message) {}

namespace {

Part build_part(const PartSpec& spec, int object_index, int part_index) {
  Part part;
  try {
    part.hull = ConvexHull::build(spec.points);
  } catch (const HullError& e) {
    throw SceneError(object_index, part_index, e.what());
  }
  part.bounds = Box::empty();
  for (const Vec3& v : part.hull.vertices()) part.bounds.extend(v);
  part.center = part.bounds.center();
  for (const Vec3& v : part.hull.vertices())
    part.radius = std::max(part.radius, (v - part.center).norm());
  part.point_count = spec.points.size();
  return part;
}

}  // namespace

Scene Scene::build(const SceneSpec& spec) {
  Scene scene;
  scene.name_ = spec.name;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const ObjectSpec& o = spec.objects[i];
    const int oi = static_cast<int>(i);
    if (!(o.stiffness > 0.0) || !std::isfinite(o.stiffness))
      throw SceneError(oi, -1, "stiffness must be a finite number > 0");
    if (o.max_penetration && (!(*o.max_penetration >= 0.0) || !std::isfinite(*o.max_penetration)))
      throw SceneError(oi, -1, "max_penetration must be a finite number >= 0");
    if (o.parts.empty()) throw SceneError(oi, -1, "an object needs at least one part");
    Object object;
    object.name = o.name;
    object.stiffness = o.stiffness;
    object.max_penetration = o.max_penetration;
    object.bounds = Box::empty();
    for (std::size_t j = 0; j < o.parts.size(); ++j) {
      object.parts.push_back(build_part(o.parts[j], oi, static_cast<int>(j)));
      object.bounds.extend(object.parts.back().bounds);
    }
    scene.bounds_.extend(object.bounds);
    scene.objects_.push_back(std::move(object));
  }
  if (scene.objects_.empty()) throw SceneError(-1, -1, "a scene needs at least one object");
  std::vector<Box> boxes;
  std::vector<PartRef> refs;
  for (std::size_t o = 0; o < scene.objects_.size(); ++o)
    for (std::size_t p = 0; p < scene.objects_[o].parts.size(); ++p)
      boxes.push_back(scene.objects_[o].parts[p].bounds), refs.push_back({int(o), int(p)});
  scene.broad_phase_ = BroadPhase(boxes, refs);
  return scene;
}

std::size_t Scene::part_count() const {
  std::size_t n = 0;
  for (const Object& o : objects_) n += o.parts.size();
  return n;
}

}  // namespace mirsplan

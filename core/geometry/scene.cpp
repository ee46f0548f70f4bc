#include <algorithm>
#include <cmath>
#include <exception>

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

Part build_part(const PartSpec& spec) {
  Part part;
  part.hull = ConvexHull::build(spec.points);
  part.bounds = Box::empty();
  for (const Vec3& v : part.hull.vertices()) part.bounds.extend(v);
  part.center = part.bounds.center();
  for (const Vec3& v : part.hull.vertices())
    part.radius = std::max(part.radius, (v - part.center).norm());
  part.point_count = spec.points.size();
  return part;
}

// What is wrong with the object's own fields (its parts aside), or "".
std::string object_problem(const ObjectSpec& o) {
  if (!(o.stiffness > 0.0) || !std::isfinite(o.stiffness))
    return "stiffness must be a finite number > 0";
  if (o.max_penetration && (!(*o.max_penetration >= 0.0) || !std::isfinite(*o.max_penetration)))
    return "max_penetration must be a finite number >= 0";
  if (o.parts.empty()) return "an object needs at least one part";
  return "";
}

struct PartTask {
  int object, part;
  std::size_t points;
};

}  // namespace

Scene Scene::build(const SceneSpec& spec, const TaskRunner* runner) {
  // Errors are thrown in the order a one-by-one build meets them: an object's
  // fields before its parts. So the parts of the objects up to the first one
  // with a bad field are built, and nothing after it.
  std::size_t valid_objects = 0;
  std::string problem;
  while (valid_objects < spec.objects.size() &&
         (problem = object_problem(spec.objects[valid_objects])).empty())
    ++valid_objects;

  // One task a part, the largest first, so that no big hull starts last.
  std::vector<PartTask> tasks;
  std::vector<std::size_t> first_task(valid_objects + 1, 0);
  for (std::size_t i = 0; i < valid_objects; ++i) {
    first_task[i] = tasks.size();
    const auto& parts = spec.objects[i].parts;
    for (std::size_t j = 0; j < parts.size(); ++j)
      tasks.push_back({static_cast<int>(i), static_cast<int>(j), parts[j].points.size()});
  }
  first_task[valid_objects] = tasks.size();
  std::vector<int> order(tasks.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return tasks[a].points > tasks[b].points; });
  std::vector<Part> built(tasks.size());
  std::vector<std::exception_ptr> failures(tasks.size());
  const auto build_one = [&](int k) {
    const PartTask& t = tasks[order[k]];
    try {
      built[order[k]] = build_part(spec.objects[t.object].parts[t.part]);
    } catch (...) {  // a task must not throw; rethrown below, in document order
      failures[order[k]] = std::current_exception();
    }
  };
  const SerialRunner serial;
  (runner ? runner : &serial)->run(static_cast<int>(tasks.size()), build_one);

  Scene scene;
  scene.name_ = spec.name;
  scene.coordinate_system_ = spec.coordinate_system;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const ObjectSpec& o = spec.objects[i];
    const int oi = static_cast<int>(i);
    if (i == valid_objects) throw SceneError(oi, -1, problem);
    Object object;
    object.name = o.name;
    object.stiffness = o.stiffness;
    object.max_penetration = o.max_penetration;
    object.bounds = Box::empty();
    for (std::size_t k = first_task[i]; k < first_task[i + 1]; ++k) {
      if (failures[k]) {
        try {
          std::rethrow_exception(failures[k]);
        } catch (const HullError& e) {
          throw SceneError(oi, tasks[k].part, e.what());
        }
      }
      object.bounds.extend(built[k].bounds);
      object.parts.push_back(std::move(built[k]));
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

std::size_t Scene::memory_bytes() const {
  std::size_t n = sizeof(Scene) + name_.capacity() + broad_phase_.memory_bytes() +
                  objects_.capacity() * sizeof(Object);
  for (const Object& o : objects_) {
    n += o.name.capacity() + o.parts.capacity() * sizeof(Part);
    for (const Part& p : o.parts) n += p.hull.memory_bytes();
  }
  return n;
}

}  // namespace mirsplan

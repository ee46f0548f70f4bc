// The scene (docs/model.md, item 1): objects (organs) with a stiffness
// factor, an optional damage threshold and one or more convex parts. SceneSpec
// is the input as the user gives it; Scene is the built form, hulls included.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <mirsplan/broad_phase.h>
#include <mirsplan/convex_hull.h>
#include <mirsplan/geometry.h>
#include <mirsplan/task_runner.h>

namespace mirsplan {

struct PartSpec {
  std::vector<Vec3> points;  // surface points ("surflets"); the part is their hull
};

struct ObjectSpec {
  std::string name;
  double stiffness = 1.0;                 // e_o > 0 (paper eq. 3)
  std::optional<double> max_penetration;  // mm; 0 = must be avoided entirely
  std::vector<PartSpec> parts;
};

// The patient frame the scene's coordinates are in (docs/model.md, "The
// scene's coordinate system"): "LPS" or "RAS", empty when the scene does not
// say (unknown). Only exports read it; nothing is converted.
struct SceneSpec {
  std::string name;
  std::vector<ObjectSpec> objects;
  std::string coordinate_system = "";  // (initialised: aggregate initialisers may omit it)
};

struct Part {
  ConvexHull hull;
  Box bounds;         // axis-aligned bounds of the hull
  Vec3 center;        // centre of the bounds
  double radius = 0;  // bounding sphere about `center`
  std::size_t point_count = 0;
};

struct Object {
  std::string name;
  double stiffness = 1.0;
  std::optional<double> max_penetration;
  std::vector<Part> parts;
  Box bounds;
};

// Raised for degenerate input; names the object and part it comes from.
class SceneError : public std::runtime_error {
 public:
  SceneError(int object_index, int part_index, const std::string& message);
  int object_index() const { return object_index_; }
  int part_index() const { return part_index_; }  // -1 when the error is about the object
  const std::string& detail() const { return detail_; }

 private:
  int object_index_;
  int part_index_;
  std::string detail_;
};

class Scene {
 public:
  // Builds every part's hull once. Throws SceneError (first error found) for
  // degenerate input: fewer than 4 points, non-finite coordinates, points that
  // are collinear or coplanar, stiffness <= 0, max_penetration < 0, no parts.
  // With a runner the hulls are built in parallel (one task a part, largest
  // first); the scene and the error thrown are the same as without.
  static Scene build(const SceneSpec& spec, const TaskRunner* runner = nullptr);

  const std::string& name() const { return name_; }
  const std::string& coordinate_system() const { return coordinate_system_; }  // "" if unknown
  const std::vector<Object>& objects() const { return objects_; }
  const Box& bounds() const { return bounds_; }
  std::size_t part_count() const;
  // Heap bytes the built scene holds (hulls, broad phase, names), to within
  // the allocator's per-block overhead: what a cache of scenes is bounded by.
  std::size_t memory_bytes() const;
  // Every part's box in one hierarchy: parts_overlapping(box) visits only
  // the parts whose boxes overlap `box`, without a pass over all objects.
  const BroadPhase& broad_phase() const { return broad_phase_; }

 private:
  std::string name_;
  std::string coordinate_system_;
  std::vector<Object> objects_;
  Box bounds_ = Box::empty();
  BroadPhase broad_phase_;
};

}  // namespace mirsplan

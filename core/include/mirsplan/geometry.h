// Basic geometric value types shared by every core module.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mirsplan {

using Vec3 = Eigen::Vector3d;

// Axis-aligned box; also the plan's bounding box (docs/model.md, item 7).
struct Box {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();

  static Box empty();
  void extend(const Vec3& p);
  void extend(const Box& b);
  Box grown(double margin) const;
  bool contains(const Vec3& p) const;
  bool overlaps(const Box& b) const;
  Vec3 extent() const { return max - min; }
  Vec3 center() const { return 0.5 * (min + max); }
};

}  // namespace mirsplan

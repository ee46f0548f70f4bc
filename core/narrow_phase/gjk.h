// GJK on a Minkowski difference D (Gilbert, Johnson, Keerthi 1988): decides
// whether the origin lies in D and, when it does not, how far it is from D.
// When it does, the final simplex seeds EPA.
#pragma once

#include <cmath>

#include <mirsplan/geometry.h>

#include "narrow_phase/gjk_simplex.h"

namespace mirsplan {

struct GjkResult {
  bool intersecting = false;
  double distance = 0.0;        // origin to D when not intersecting (exact only in distance mode)
  Vec3 closest = Vec3::Zero();  // the point of D nearest the origin (distance mode)
  Vec3 separating =
      Vec3::Zero();  // when separated: D lies on the side of the plane v.x = c > 0 this points to
  Simplex simplex;   // contains the origin (or touches it) when intersecting
};

enum class GjkMode {
  intersection,  // stop as soon as a separating plane is found
  distance,      // converge to the distance when separated
};

// `scale` is a length of the problem (mm), for the relative tolerances.
template <class Support>
GjkResult gjk(const Support& support, GjkMode mode, double scale) {
  constexpr int kMaxIterations = 128;
  const double touch2 = (1e-12 * scale) * (1e-12 * scale);
  GjkResult result;
  Simplex& s = result.simplex;
  Vec3 d = support.interior_direction();
  if (d.squaredNorm() < touch2) d = Vec3(1, 0, 0);
  Vec3 v = support(-d);
  s.push(v);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double vv = v.squaredNorm();
    if (vv <= touch2) {
      result.intersecting = true;
      return result;
    }
    const Vec3 w = support(-v);
    const double vw = v.dot(w);
    if (mode == GjkMode::intersection && vw > 0.0) {
      // -v separates: the origin lies beyond D's support plane in that direction.
      result.distance = vw / std::sqrt(vv);
      result.separating = v;
      return result;
    }
    if (vv - vw <= 1e-12 * vv) {  // no progress: v is the closest point
      result.distance = std::sqrt(vv);
      result.closest = v;
      result.separating = v;
      return result;
    }
    s.push(w);
    v = s.reduce_to_closest();
    if (s.size == 4) {
      result.intersecting = true;
      return result;
    }
  }
  result.distance = std::sqrt(v.squaredNorm());
  result.closest = v;
  result.intersecting = result.distance <= 1e-12 * scale;
  return result;
}

}  // namespace mirsplan

// The GJK simplex (1 to 4 points of the Minkowski difference) and its
// closest point to the origin, reducing it to the smallest sub-simplex
// that holds that point (Ericson, Real-Time Collision Detection, 5.1).
#pragma once

#include <mirsplan/geometry.h>

namespace mirsplan {

struct Simplex {
  Vec3 points[4];
  int size = 0;

  void push(const Vec3& p) { points[size++] = p; }
  // Replaces the simplex by the sub-simplex nearest the origin and returns
  // the nearest point. With 4 points and the origin inside (or on the
  // boundary of) the tetrahedron it keeps all 4 and returns the origin.
  Vec3 reduce_to_closest();
};

}  // namespace mirsplan

// A point of a Bézier curve by de Casteljau's construction: repeated linear
// interpolation, independent of the Bernstein form that bezier_point and
// BezierSampler use, so the tests can check those against it.
#pragma once

#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan::test {

inline Vec3 de_casteljau(const std::vector<Vec3>& control_points, double u) {
  std::vector<Vec3> points = control_points;
  for (std::size_t level = points.size() - 1; level > 0; --level)
    for (std::size_t i = 0; i < level; ++i) points[i] = (1.0 - u) * points[i] + u * points[i + 1];
  return points[0];
}

}  // namespace mirsplan::test

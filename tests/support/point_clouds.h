// Point clouds with known geometry, shared by the penetration tests.
#pragma once

#include <cmath>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan::test {

// n points on a sphere, evenly spread by the golden-angle (Fibonacci) lattice.
inline std::vector<Vec3> fibonacci_sphere(int n, double radius, const Vec3& center) {
  std::vector<Vec3> points;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / n;
    const double rho = std::sqrt(1.0 - z * z);
    points.push_back(center +
                     radius * Vec3(rho * std::cos(golden * i), rho * std::sin(golden * i), z));
  }
  return points;
}

// The 8 corners of the box [lo, hi].
inline std::vector<Vec3> box_points(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return p;
}

}  // namespace mirsplan::test

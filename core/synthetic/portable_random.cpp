#include "synthetic/portable_random.h"

#include <algorithm>
#include <cmath>

namespace mirsplan::synthetic {

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

Vec3 random_unit_vector(Rng& rng) {
  const double z = uniform(rng, -1.0, 1.0);
  const double phi = uniform(rng, 0.0, 2.0 * kPi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

Mat3 random_rotation(Rng& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                             b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3));
  return q.normalized().toRotationMatrix();
}

Mat3 small_rotation(Rng& rng, double max_degrees) {
  const Vec3 axis = random_unit_vector(rng);
  const double angle = uniform(rng, -max_degrees, max_degrees) * kPi / 180.0;
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace mirsplan::synthetic

// Portable randomness for the synthetic abdomen: the engine's output is fixed
// by the standard, the distributions are not, so doubles, directions and
// rotations are made here and every platform draws the same patient.
#pragma once

#include <random>

#include <mirsplan/geometry.h>

namespace mirsplan::synthetic {

using Rng = std::mt19937_64;
using Mat3 = Eigen::Matrix3d;

constexpr double kPi = 3.14159265358979323846;

double uniform01(Rng& rng);
double uniform(Rng& rng, double lo, double hi);
Vec3 random_unit_vector(Rng& rng);
// Uniform over rotations (Shoemake's unit quaternion from three uniforms).
Mat3 random_rotation(Rng& rng);
// About a random axis by up to `max_degrees`.
Mat3 small_rotation(Rng& rng, double max_degrees);

}  // namespace mirsplan::synthetic

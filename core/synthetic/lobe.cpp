#include "synthetic/lobe.h"

#include <algorithm>
#include <cmath>

namespace mirsplan::synthetic {
namespace {

constexpr int kMinLobePoints = 10;  // well above the 4 a hull needs

// Surface area (Knud Thomsen's approximation, within about 1 %): shares the
// organ's points between its lobes.
double surface_area(const Lobe& lobe) {
  const double p = 1.6075;
  const Vec3 s = lobe.semi_axes;
  const double ab = std::pow(s.x() * s.y(), p), ac = std::pow(s.x() * s.z(), p),
               bc = std::pow(s.y() * s.z(), p);
  return 4.0 * kPi * std::pow((ab + ac + bc) / 3.0, 1.0 / p);
}

// A Fibonacci sphere (an even spread) under a random spin, with a little
// jitter so that the points are in general position, mapped onto the lobe.
std::vector<Vec3> sample_surface(const Lobe& lobe, int count, Rng& rng) {
  const Mat3 spin = random_rotation(rng);
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> points;
  points.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0 + uniform(rng, -0.3, 0.3)) / count;
    const double phi = golden_angle * k + uniform(rng, -0.2, 0.2);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 unit = spin * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    points.push_back(round_cents(lobe.centre + lobe.rotation * lobe.semi_axes.cwiseProduct(unit)));
  }
  return points;
}

// `total` points shared by area, cumulatively rounded so that they add up.
std::vector<int> share_points(const std::vector<Lobe>& lobes, int total) {
  double area_sum = 0.0;
  for (const Lobe& lobe : lobes) area_sum += surface_area(lobe);
  std::vector<int> counts;
  double cumulative = 0.0;
  long given = 0;
  for (const Lobe& lobe : lobes) {
    cumulative += surface_area(lobe) / area_sum;
    const long upto = std::lround(cumulative * total);
    counts.push_back(std::max<int>(kMinLobePoints, static_cast<int>(upto - given)));
    given = upto;
  }
  return counts;
}

}  // namespace

double round_cents(double x) { return std::round(x * 100.0) / 100.0; }
Vec3 round_cents(const Vec3& p) {
  return Vec3(round_cents(p.x()), round_cents(p.y()), round_cents(p.z()));
}

double ellipsoid_level(const Lobe& lobe, const Vec3& p, double grow) {
  const Vec3 q = lobe.rotation.transpose() * (p - lobe.centre);
  return (q.array() / (lobe.semi_axes.array() + grow)).square().sum();
}

Vec3 half_extent(const Lobe& lobe) {
  const Mat3 scaled = lobe.rotation * lobe.semi_axes.asDiagonal();
  return scaled.rowwise().norm();
}

double bounding_radius(const Lobe& lobe) { return lobe.semi_axes.maxCoeff(); }

Vec3 surface_point_with_normal(const Lobe& lobe, const Vec3& normal) {
  const Vec3 n = lobe.rotation.transpose() * normal;
  const Vec3 s2 = lobe.semi_axes.array().square();
  const Vec3 q = s2.cwiseProduct(n) / std::sqrt(s2.dot(n.cwiseProduct(n)));
  return lobe.centre + lobe.rotation * q;
}

ObjectSpec to_object(const Organ& organ, int points, Rng& rng) {
  ObjectSpec object;
  object.name = organ.name;
  object.stiffness = organ.stiffness;
  object.max_penetration = organ.max_penetration;
  const std::vector<int> counts = share_points(organ.lobes, points);
  for (std::size_t l = 0; l < organ.lobes.size(); ++l)
    object.parts.push_back(PartSpec{sample_surface(organ.lobes[l], counts[l], rng)});
  return object;
}

double top_of(const std::vector<Organ>& organs) {
  double top = -1e300;
  for (const Organ& organ : organs)
    for (const Lobe& lobe : organ.lobes)
      top = std::max(top, lobe.centre.z() + half_extent(lobe).z());
  return top;
}

}  // namespace mirsplan::synthetic

#include "synthetic/clutter.h"

#include <cmath>
#include <string>
#include <utility>

namespace mirsplan::synthetic {
namespace {

constexpr double kClutterReach = 45;  // mm from the straight line, at most
constexpr double kClutterClear = 6;   // mm around the start, the goal and the vessel
constexpr int kClutterTries = 400;    // placements tried per loop

Organ make_bowel_loop(int index, const Vec3& start, const Vec3& goal, Rng& rng) {
  Organ loop;
  loop.name = "bowel_loop_" + std::to_string(index + 1);
  loop.stiffness = std::round(uniform(rng, 0.3, 0.8) * 10.0) / 10.0;
  const Vec3 axis = (goal - start).normalized();
  const Vec3 side = axis.unitOrthogonal(), up = axis.cross(side);
  const double t = uniform(rng, 0.1, 0.9), angle = uniform(rng, 0.0, 2.0 * kPi);
  const double reach = kClutterReach * std::sqrt(uniform01(rng));  // even over the disc
  Lobe lobe;
  lobe.centre =
      start + t * (goal - start) + reach * (std::cos(angle) * side + std::sin(angle) * up);
  lobe.rotation = random_rotation(rng);
  lobe.semi_axes = Vec3(uniform(rng, 12, 20), uniform(rng, 6, 9), uniform(rng, 6, 9));
  loop.lobes.push_back(lobe);
  if (index % 2 == 1) {  // a bend: a second lobe off the first one's end
    Lobe bend = lobe;
    bend.rotation = small_rotation(rng, 60.0) * lobe.rotation;
    bend.centre =
        lobe.centre + 0.8 * lobe.semi_axes.x() * (lobe.rotation.col(0) + bend.rotation.col(0));
    loop.lobes.push_back(bend);
  }
  return loop;
}

bool loop_fits(const Organ& loop, const std::vector<Organ>& organs, const Vec3& start,
               const Vec3& goal, double wall_z, double probe_radius) {
  for (const Lobe& lobe : loop.lobes) {
    if (lobe.centre.z() + half_extent(lobe).z() > wall_z - kClutterClear) return false;
    const double clear = probe_radius + kClutterClear;
    if (ellipsoid_level(lobe, start, clear) <= 1.0 || ellipsoid_level(lobe, goal, clear) <= 1.0)
      return false;
    for (const Organ& organ : organs)
      for (const Lobe& other : organ.lobes) {
        const bool vessel = organ.max_penetration && *organ.max_penetration == 0.0;
        if (vessel && (lobe.centre - other.centre).norm() <
                          bounding_radius(lobe) + bounding_radius(other) + clear)
          return false;
        if (ellipsoid_level(other, lobe.centre) <= 1.0) return false;
      }
  }
  return true;
}

}  // namespace

std::vector<Organ> pack_clutter(int count, const std::vector<Organ>& organs, const Vec3& start,
                                const Vec3& goal, double wall_z, double probe_radius, Rng& rng) {
  std::vector<Organ> all = organs, loops;
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < kClutterTries; ++attempt) {
      Organ loop = make_bowel_loop(i, start, goal, rng);
      if (!loop_fits(loop, all, start, goal, wall_z, probe_radius)) continue;
      all.push_back(loop);
      loops.push_back(std::move(loop));
      break;
    }
  }
  return loops;
}

}  // namespace mirsplan::synthetic

#include "synthetic/approach.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mirsplan::synthetic {
namespace {

constexpr double kGoalClearance = 3;  // goal this far outside the target's surface

struct LobeRef {
  const Lobe* lobe;
  int organ;
};

bool inside_any(const std::vector<LobeRef>& lobes, const Vec3& p, double grow) {
  for (const LobeRef& ref : lobes)
    if (ellipsoid_level(*ref.lobe, p, grow) <= 1.0) return true;
  return false;
}

// Goals 3 mm out along normals within 40 degrees of anterior, clear of every lobe.
std::vector<std::pair<Vec3, Vec3>> goal_candidates(const Lobe& target,
                                                   const std::vector<LobeRef>& lobes) {
  std::vector<std::pair<Vec3, Vec3>> goals;  // (goal, normal)
  for (int tilt = 0; tilt <= 40; tilt += 20) {
    for (int azimuth = 0; azimuth < (tilt == 0 ? 1 : 8); ++azimuth) {
      const double t = tilt * kPi / 180.0, a = azimuth * kPi / 4.0;
      const Vec3 normal(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      const Vec3 goal =
          round_cents(surface_point_with_normal(target, normal) + kGoalClearance * normal);
      if (!inside_any(lobes, goal, 1.0)) goals.emplace_back(goal, normal);
    }
  }
  return goals;
}

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// How many organs other than the target the straight line start..goal goes
// well inside of; -1 when it comes near the vessel or enters the target.
int count_crossings(const Vec3& start, const Vec3& goal, const std::vector<LobeRef>& lobes,
                    const std::vector<Organ>& organs, int target, double probe_radius) {
  constexpr int kSamples = 100;
  std::vector<const LobeRef*> near;
  for (const LobeRef& ref : lobes)
    if (segment_distance(start, goal, ref.lobe->centre) <=
        bounding_radius(*ref.lobe) + probe_radius + 5.0)
      near.push_back(&ref);
  std::vector<bool> crossed(organs.size(), false);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 p = start + (goal - start) * (i / double(kSamples - 1));
    for (const LobeRef* ref : near) {
      const Organ& organ = organs[ref->organ];
      const bool vessel = organ.max_penetration && *organ.max_penetration == 0.0;
      if (vessel && ellipsoid_level(*ref->lobe, p, probe_radius + 3.0) <= 1.0) return -1;
      if (ref->organ == target && ellipsoid_level(*ref->lobe, p) <= 1.0) return -1;
      // 0.7: inside the lobe shrunk by 16 %, so inside the hull of its points too.
      if (ellipsoid_level(*ref->lobe, p) <= 0.7) crossed[ref->organ] = true;
    }
  }
  return static_cast<int>(std::count(crossed.begin(), crossed.end(), true));
}

}  // namespace

Approach choose_approach(const std::vector<Organ>& organs, int target, double wall_z,
                         double probe_radius) {
  std::vector<LobeRef> lobes;
  for (std::size_t o = 0; o < organs.size(); ++o)
    for (const Lobe& lobe : organs[o].lobes) lobes.push_back({&lobe, static_cast<int>(o)});
  const Lobe& target_lobe = organs[target].lobes.front();
  Approach best;
  for (const auto& [goal, normal] : goal_candidates(target_lobe, lobes)) {
    for (int j = -8; j <= 8; ++j) {
      for (int i = -8; i <= 8; ++i) {
        const Vec3 entry = round_cents(Vec3(goal.x() + 10.0 * i, goal.y() + 10.0 * j, wall_z));
        const Vec3 way_in = (entry - goal).normalized();
        const double alignment = way_in.dot(normal);
        if (alignment < std::cos(kPi / 4)) continue;
        const Vec3 start = entry - kTrocarDepth * way_in;
        const int crossings =
            std::min(3, count_crossings(start, goal, lobes, organs, target, probe_radius));
        if (crossings > best.crossings ||
            (crossings == best.crossings && alignment > best.alignment + 1e-12))
          best = {entry, goal, crossings, alignment};
      }
    }
  }
  if (best.crossings >= 0) return best;
  // Nothing clear of the vessel: straight down onto the target's top.
  Vec3 goal = surface_point_with_normal(target_lobe, Vec3::UnitZ());
  do goal = round_cents(goal + Vec3(0, 0, 1));
  while (inside_any(lobes, goal, 1.0));
  return {Vec3(goal.x(), goal.y(), wall_z), goal, 0, 1.0};
}

}  // namespace mirsplan::synthetic

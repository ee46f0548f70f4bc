// Clutter for the synthetic abdomen: small soft bowel loops (one or two bent
// lobes each) packed around the straight way from the start to the goal, so
// that every way to the target crosses or skirts many of them. They keep
// clear of the start, the goal and the vessel, and their centres lie outside
// every lobe so far.
#pragma once

#include <vector>

#include "synthetic/lobe.h"

namespace mirsplan::synthetic {

// Up to `count` loops (fewer when no placement fits), after `organs`,
// below `wall_z`, drawn from `rng`.
std::vector<Organ> pack_clutter(int count, const std::vector<Organ>& organs, const Vec3& start,
                                const Vec3& goal, double wall_z, double probe_radius, Rng& rng);

}  // namespace mirsplan::synthetic

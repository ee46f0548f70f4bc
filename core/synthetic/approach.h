// The synthetic abdomen's request: the goal just outside the target organ,
// the entry point (port) on the anterior wall, chosen like the HuBMAP
// requests' from a grid of candidates.
#pragma once

#include <vector>

#include "synthetic/lobe.h"

namespace mirsplan::synthetic {

constexpr double kTrocarDepth = 15;  // start = entry + 15 mm towards the goal

struct Approach {
  Vec3 entry, goal;
  int crossings = -1;
  double alignment = -2.0;  // cos(angle) between the goal's normal and the way in
};

// Candidate ports on a 10 mm grid of the wall around the goal: the line
// should cross up to three organs (a plan then has to curve to do better),
// miss the vessel, and meet the target's surface as squarely as it can.
Approach choose_approach(const std::vector<Organ>& organs, int target, double wall_z,
                         double probe_radius);

}  // namespace mirsplan::synthetic

// The probe's clearance to a part it does not penetrate: the distance between
// the two bodies, for the optional safety-margin term of the objective.
#pragma once

#include <optional>

#include <mirsplan/geometry.h>
#include <mirsplan/probe.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct Clearance {
  double distance = 0.0;          // mm, >= 0
  Vec3 direction = Vec3::Zero();  // unit: moving the probe along it increases the distance
};

// The clearance when it is below `limit`; nothing when it is `limit` or more.
// Overlapping or touching bodies give distance 0 and no direction.
std::optional<Clearance> clearance_below(const ProbePose& probe, const Part& part, double limit);

}  // namespace mirsplan

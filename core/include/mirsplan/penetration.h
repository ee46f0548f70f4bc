// Penetration depth of the probe against one convex part (paper eq. 2):
// PD = min{ |t| : interior(A - t) ∩ B = ∅ }, 0 when they are disjoint.
// Shaped like FCL's queries: pose and part in, a result struct out; engines
// are interchangeable and chosen by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/probe.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct PenetrationResult {
  double depth = 0.0;          // mm; 0 when disjoint or touching
  Vec3 normal = Vec3::Zero();  // direction to move the probe by `depth` to separate
  bool intersecting = false;
};

class PenetrationEngine {
 public:
  virtual ~PenetrationEngine() = default;
  virtual const char* name() const = 0;
  virtual bool supports(ProbeShape shape) const {
    (void)shape;
    return true;
  }
  // True when the depth is the exact minimum translation distance (to rounding).
  virtual bool exact() const = 0;
  virtual PenetrationResult penetration_depth(const ProbePose& probe, const Part& part) const = 0;
  // The same when the depth is at least `floor` (mm); otherwise the engine may
  // stop as soon as it has proved depth < floor, and return some depth < floor.
  // For the deepest of several parts: a part that cannot beat the deepest so
  // far needs no exact depth.
  virtual PenetrationResult penetration_depth_above(const ProbePose& probe, const Part& part,
                                                    double floor) const {
    (void)floor;
    return penetration_depth(probe, part);
  }
};

// Engine names: "exact" (default; own GJK + EPA with horizon expansion),
// "ccd-epa" (libccd's EPA, as the paper used), "ccd-mpr" (libccd's MPR: fast,
// approximate), "reference" (hull of the Minkowski difference by qhull; prism
// only, slow: the yardstick for the others). Returns nullptr for an unknown name.
std::unique_ptr<PenetrationEngine> make_engine(const std::string& name);
const std::vector<std::string>& engine_names();
constexpr const char* kDefaultEngine = "exact";

}  // namespace mirsplan

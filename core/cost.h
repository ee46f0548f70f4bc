// The cost of a pose, PD(T) = sum_o e_o PD_o(T) (paper eq. 3), with PD_o the
// deepest of the object's parts, and of a trajectory, G = sum_i PD(C(u_i))
// (paper eq. 8). Also the pose's share of the optional safety-margin term and
// the gradient of both with respect to the tip, for the gradient optimisers.
#pragma once

#include <optional>
#include <vector>

#include "core/geometry.h"
#include "core/penetration.h"
#include "core/probe.h"
#include "core/scene.h"

namespace mirsplan {

struct TraceSample {
  std::optional<double> u;           // absent for an explicit list of tips
  Vec3 tip = Vec3::Zero();
  double pd = 0.0;                   // stiffness-weighted sum
  std::vector<double> pd_by_object;  // unweighted, mm, one per scene object
};

// One pose's terms of the objective.
struct PoseTerms {
  double pd = 0.0;      // PD(T), paper eq. 3
  double margin = 0.0;  // sum_o e_o (m - clearance_o)+, m for a penetrated object
  // d(pd + margin)/dT. A contact point at fraction s of the way from E to T
  // moves by s dT, so a contact with separating normal n gives -s e_o n.
  Vec3 gradient = Vec3::Zero();
};

class CostFunction {
 public:
  CostFunction(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
               const PenetrationEngine& engine);

  // PD(T). When `pd_by_object` is given (size = objects), it receives PD_o.
  double pose_cost(const Vec3& tip, double* pd_by_object = nullptr) const;
  // PD(T), the margin term for `safety_margin` (mm, 0 = none) and their gradient.
  PoseTerms pose_terms(const Vec3& tip, double safety_margin) const;
  // G over the given tip positions.
  double trajectory_cost(const std::vector<Vec3>& tips) const;
  TraceSample trace_sample(const Vec3& tip) const;
  const Scene& scene() const { return scene_; }
  const Vec3& entry_point() const { return entry_point_; }

 private:
  // The deepest part of object o against the pose (nullptr part when none is penetrated).
  struct Contact {
    double depth = 0.0;
    Vec3 normal = Vec3::Zero();
    const Part* part = nullptr;
  };
  Contact deepest_contact(const ProbePose& pose, const Object& object) const;

  const Scene& scene_;
  ProbeSpec probe_;
  Vec3 entry_point_;
  const PenetrationEngine& engine_;
};

}  // namespace mirsplan

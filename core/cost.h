// The cost of a pose, PD(T) = sum_o e_o PD_o(T) (paper eq. 3), with PD_o the
// deepest of the object's parts, and of a trajectory, G = sum_i PD(C(u_i))
// (paper eq. 8).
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

class CostFunction {
 public:
  CostFunction(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
               const PenetrationEngine& engine);

  // PD(T). When `pd_by_object` is given (size = objects), it receives PD_o.
  double pose_cost(const Vec3& tip, double* pd_by_object = nullptr) const;
  // G over the given tip positions.
  double trajectory_cost(const std::vector<Vec3>& tips) const;
  TraceSample trace_sample(const Vec3& tip) const;
  const Scene& scene() const { return scene_; }

 private:
  const Scene& scene_;
  ProbeSpec probe_;
  Vec3 entry_point_;
  const PenetrationEngine& engine_;
};

}  // namespace mirsplan

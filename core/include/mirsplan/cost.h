// The cost of a pose, PD(T) = sum_o e_o PD_o(T) (paper eq. 3), with PD_o the
// deepest of the object's parts, and of a trajectory, G = sum_i PD(C(u_i))
// (paper eq. 8). Also the pose's share of the optional safety-margin term and
// the gradient of both with respect to the tip, for the gradient optimisers.
#pragma once

#include <optional>
#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/penetration.h>
#include <mirsplan/probe.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct TraceSample {
  std::optional<double> u;  // absent for an explicit list of tips
  Vec3 tip = Vec3::Zero();
  double pd = 0.0;                   // stiffness-weighted sum
  std::vector<double> pd_by_object;  // unweighted, mm, one per scene object
};

// One pose's terms of the objective.
struct PoseTerms {
  double pd = 0.0;      // PD(T), paper eq. 3
  double margin = 0.0;  // sum_o e_o (m - clearance_o)+, m for a penetrated object
  // d(pd + margin)/dT, approximate. A contact point at fraction s of the way
  // from E to T moves by s dT, so a contact with separating normal n gives
  // -s e_o n; s is estimated from the features in contact (cost.cpp).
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
  const Scene& scene() const { return scene_; }
  const Vec3& entry_point() const { return entry_point_; }
  const ProbeSpec& probe() const { return probe_; }

 public:
  // What one pose touches, per object: the deepest part penetrated and, for
  // the margin term, the nearest part within the margin. Only the objects the
  // broad phase reached are listed (ascending), so a scene of thousands of
  // organs costs what the few near the probe cost.
  struct Contact {
    double depth = 0.0;  // PD_o
    Vec3 normal = Vec3::Zero();
    const Part* part = nullptr;  // the deepest part, when penetrated
    double clearance = 0.0;      // to `near`, when not penetrated
    Vec3 direction = Vec3::Zero();
    const Part* near = nullptr;
    bool listed = false;
  };
  struct Contacts {
    std::vector<Contact> by_object;  // all zero outside the listed ones
    std::vector<int> listed;         // objects reached, ascending
  };

 private:
  // Fills `contacts` (left all zero by the previous call) for the pose; with a
  // margin > 0, also the nearest part within it of every object not penetrated.
  void find_contacts(const ProbePose& pose, double safety_margin, Contacts& contacts) const;

  const Scene& scene_;
  ProbeSpec probe_;
  Vec3 entry_point_;
  const PenetrationEngine& engine_;
};

}  // namespace mirsplan

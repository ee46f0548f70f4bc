// What the optimisers minimise: G (paper eq. 8), plus two optional terms the
// paper lacks, both off by default so that the objective is the paper's G:
// a safety margin (penalise clearance below it, so the path does not graze
// the organs) and a length weight (prefer shorter tip paths among equal ones).
//   J = sum_i [PD(T_i) + sum_o e_o (m - clearance_o(T_i))+] + w sum_i |T_{i+1} - T_i|
#pragma once

#include <vector>

#include <mirsplan/bezier.h>
#include <mirsplan/cost.h>
#include <mirsplan/geometry.h>

namespace mirsplan {

struct ObjectiveTerms {
  double safety_margin = 0.0;  // mm; 0 = off
  double length_weight = 0.0;  // cost per mm of tip path; 0 = off
  bool any() const { return safety_margin > 0.0 || length_weight > 0.0; }
};

// J over the interior control points x = (P_1..P_{d-1}), 3(d-1) numbers.
// Safe to call from several threads at once.
class TrajectoryObjective {
 public:
  TrajectoryObjective(const CostFunction& cost, const BezierSampler& sampler, const Vec3& start,
                      const Vec3& goal, const ObjectiveTerms& terms);
  int dimension() const { return 3 * (sampler_.degree() - 1); }
  // J(x), and dJ/dx into `gradient` (dimension() numbers) when it is not null.
  // The gradient is the chain rule through the Bézier weights of each pose's
  // contact gradient (CostFunction::pose_terms), itself an estimate: close for
  // a smooth contact, approximate at edges and where contacts switch.
  double operator()(const double* x, double* gradient) const;
  // G(x) alone (J without the optional terms).
  double cost(const double* x) const;
  std::vector<Vec3> control_points(const double* x) const;
  // The tip path's length, sum_i |T_{i+1} - T_i| over the samples (mm).
  double path_length(const double* x) const;

 private:
  std::vector<Vec3> tips(const double* x) const;

  const CostFunction& cost_;
  const BezierSampler& sampler_;
  Vec3 start_, goal_;
  ObjectiveTerms terms_;
};

double path_length(const std::vector<Vec3>& tips);

}  // namespace mirsplan

#include <mirsplan/objective.h>

namespace mirsplan {

double path_length(const std::vector<Vec3>& tips) {
  double length = 0.0;
  for (std::size_t i = 1; i < tips.size(); ++i) length += (tips[i] - tips[i - 1]).norm();
  return length;
}

TrajectoryObjective::TrajectoryObjective(const CostFunction& cost, const BezierSampler& sampler,
                                         const Vec3& start, const Vec3& goal,
                                         const ObjectiveTerms& terms)
    : cost_(cost), sampler_(sampler), start_(start), goal_(goal), terms_(terms) {}

std::vector<Vec3> TrajectoryObjective::control_points(const double* x) const {
  const int degree = sampler_.degree();
  std::vector<Vec3> points(degree + 1);
  points.front() = start_;
  points.back() = goal_;
  for (int i = 1; i < degree; ++i)
    points[i] = Vec3(x[3 * (i - 1)], x[3 * (i - 1) + 1], x[3 * (i - 1) + 2]);
  return points;
}

std::vector<Vec3> TrajectoryObjective::tips(const double* x) const {
  std::vector<Vec3> tips;
  sampler_.sample(control_points(x), &tips);
  return tips;
}

double TrajectoryObjective::cost(const double* x) const { return cost_.trajectory_cost(tips(x)); }

double TrajectoryObjective::path_length(const double* x) const {
  return mirsplan::path_length(tips(x));
}

double TrajectoryObjective::operator()(const double* x, double* gradient) const {
  const std::vector<Vec3> t = tips(x);
  if (!gradient && !terms_.any()) return cost_.trajectory_cost(t);  // J = G (paper eq. 8)
  const int steps = sampler_.steps(), degree = sampler_.degree();
  // dJ/dT_i per sample, then through T_i = sum_k B_k(u_i) P_k to the interior P_k.
  std::vector<Vec3> by_tip(steps, Vec3::Zero());
  double total = 0.0;
  for (int i = 0; i < steps; ++i) {
    const PoseTerms p = cost_.pose_terms(t[i], terms_.safety_margin);
    total += p.pd + p.margin;
    by_tip[i] = p.gradient;
  }
  if (terms_.length_weight > 0.0) {
    for (int i = 1; i < steps; ++i) {
      const Vec3 segment = t[i] - t[i - 1];
      const double length = segment.norm();
      total += terms_.length_weight * length;
      if (length <= 0.0) continue;
      const Vec3 unit = terms_.length_weight * segment / length;
      by_tip[i] += unit;
      by_tip[i - 1] -= unit;
    }
  }
  if (gradient) {
    for (int k = 1; k < degree; ++k) {
      Vec3 g = Vec3::Zero();
      // The first and last samples are pinned to the start and goal.
      for (int i = 1; i + 1 < steps; ++i) g += sampler_.weight(i, k) * by_tip[i];
      for (int c = 0; c < 3; ++c) gradient[3 * (k - 1) + c] = g[c];
    }
  }
  return total;
}

}  // namespace mirsplan

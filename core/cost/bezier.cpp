#include <cmath>

#include <mirsplan/bezier.h>

namespace mirsplan {

void bernstein_weights(int degree, double u, double* weights) {
  // B_i^d(u) = C(d,i) u^i (1-u)^(d-i), built without pow() by the recurrence
  // over degrees (each row from the one below), which is stable for u in [0,1].
  weights[0] = 1.0;
  const double v = 1.0 - u;
  for (int d = 1; d <= degree; ++d) {
    weights[d] = u * weights[d - 1];
    for (int i = d - 1; i >= 1; --i) weights[i] = v * weights[i] + u * weights[i - 1];
    weights[0] = v * weights[0];
  }
}

Vec3 bezier_point(const std::vector<Vec3>& control_points, double u) {
  const int degree = static_cast<int>(control_points.size()) - 1;
  double weights[kMaxDegree + 1];
  bernstein_weights(degree, u, weights);
  Vec3 p = Vec3::Zero();
  for (int i = 0; i <= degree; ++i) p += weights[i] * control_points[i];
  return p;
}

std::vector<double> sample_parameters(int steps) {
  std::vector<double> u(steps);
  for (int i = 0; i < steps; ++i) u[i] = static_cast<double>(i) / (steps - 1);
  return u;
}

BezierSampler::BezierSampler(int degree, int steps)
    : degree_(degree),
      steps_(steps),
      u_(sample_parameters(steps)),
      weights_(static_cast<std::size_t>(steps) * (degree + 1)) {
  for (int i = 0; i < steps; ++i) bernstein_weights(degree, u_[i], &weights_[i * (degree + 1)]);
}

void BezierSampler::sample(const std::vector<Vec3>& control_points, std::vector<Vec3>* tips) const {
  tips->resize(steps_);
  for (int i = 0; i < steps_; ++i) {
    const double* w = &weights_[i * (degree_ + 1)];
    Vec3 p = Vec3::Zero();
    for (int k = 0; k <= degree_; ++k) p += w[k] * control_points[k];
    (*tips)[i] = p;
  }
  // The ends are the start and goal exactly, not up to rounding.
  tips->front() = control_points.front();
  tips->back() = control_points.back();
}

}  // namespace mirsplan

// Bézier trajectory of the tip (paper eq. 6-7) and its sampling (eq. 8).
#pragma once

#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

constexpr int kMinDegree = 1;
constexpr int kMaxDegree = 15;

// C(u) = sum_i B_i^d(u) P_i in the Bernstein form, d = control_points.size()-1.
Vec3 bezier_point(const std::vector<Vec3>& control_points, double u);
// u_i = i/(steps-1), i = 0..steps-1 (steps >= 2).
std::vector<double> sample_parameters(int steps);
// Bernstein weights B_i^d(u) for i = 0..degree, into `weights` (size degree+1).
void bernstein_weights(int degree, double u, double* weights);

// Precomputed Bernstein weights for a fixed degree and step count, so that the
// cost evaluation does no pow() per sample.
class BezierSampler {
 public:
  BezierSampler(int degree, int steps);
  int degree() const { return degree_; }
  int steps() const { return steps_; }
  double u(int i) const { return u_[i]; }
  // B_k^d(u_i): how far sample i moves with control point k.
  double weight(int i, int k) const { return weights_[i * (degree_ + 1) + k]; }
  // Tip positions for all samples into `tips` (resized once).
  void sample(const std::vector<Vec3>& control_points, std::vector<Vec3>* tips) const;

 private:
  int degree_, steps_;
  std::vector<double> u_;
  std::vector<double> weights_;  // steps x (degree+1)
};

}  // namespace mirsplan

// The exact signed distance to one pose of the probe, with what every point
// shares computed once per pose: the cap frame and, for the prism, its edges'
// directions. probe_signed_distance (swept_volume.h) is this for one point.
#pragma once

#include <array>

#include <mirsplan/probe.h>

namespace mirsplan {

class ProbeDistance {
 public:
  explicit ProbeDistance(const ProbePose& pose);
  // Negative inside (minus the depth), zero on the surface.
  double operator()(const Vec3& p) const;

 private:
  double polygon_distance(double x, double y) const;

  const ProbePose& pose_;
  Vec3 u_ = Vec3::Zero(), v_ = Vec3::Zero();  // the cap frame (prism)
  int sides_ = 0;
  double wedge_ = 0, apothem_ = 0, half_edge_ = 0;
  // The unit direction of edge k's midpoint in the cap frame, k = 0..sides-1.
  std::array<double, ProbeSpec::kMaxSides> mid_cos_{}, mid_sin_{};
};

}  // namespace mirsplan

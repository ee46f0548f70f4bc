// The exact signed distance to one pose of the probe (swept_volume.h).
#include "geometry/probe_distance.h"

#include <algorithm>
#include <cmath>

#include <mirsplan/bezier.h>
#include <mirsplan/swept_volume.h>

namespace mirsplan {
namespace {

// A body extruded along the axis over [0, length], from the signed distance
// `across` in its cross-section: exact when `across` is.
double extruded_distance(double across, double t, double length) {
  const double outside_ends = std::max(-t, t - length);
  const double inside = std::min(std::max(across, outside_ends), 0.0);
  const double a = std::max(across, 0.0), b = std::max(outside_ends, 0.0);
  return inside + std::sqrt(a * a + b * b);
}

}  // namespace

ProbeDistance::ProbeDistance(const ProbePose& pose) : pose_(pose) {
  if (pose.shape() != ProbeShape::prism) return;
  // The cap frame (docs/model.md, item 2) from vertex 0 = E + r u.
  u_ = (pose.vertex(0) - pose.entry()) / pose.radius();
  v_ = pose.axis().cross(u_);
  sides_ = pose.vertex_count() / 2;
  wedge_ = 2.0 * M_PI / sides_;
  apothem_ = pose.radius() * std::cos(M_PI / sides_);
  half_edge_ = pose.radius() * std::sin(M_PI / sides_);
  for (int k = 0; k < sides_; ++k) {
    mid_cos_[k] = std::cos((k + 0.5) * wedge_);
    mid_sin_[k] = std::sin((k + 0.5) * wedge_);
  }
}

// The regular polygon of the caps (vertex k at angle 2πk/n): its exact 2D
// signed distance. The wedge of edge k (between the rays to vertices k and
// k+1) holds every point whose nearest edge is k, inside or out, so the point
// is turned so that edge k's midpoint lies on +x, mirrored onto the upper
// half, and measured against that one edge (x = apothem, |y| <= half edge).
double ProbeDistance::polygon_distance(double x, double y) const {
  double angle = std::atan2(y, x);
  if (angle < 0) angle += 2.0 * M_PI;
  const int k = std::min(static_cast<int>(angle / wedge_), sides_ - 1);
  const double along = x * mid_cos_[k] + y * mid_sin_[k];
  const double across = std::abs(y * mid_cos_[k] - x * mid_sin_[k]);
  if (along <= apothem_) return along - apothem_;  // inside: the edge's line is nearest
  const double beyond = std::max(across - half_edge_, 0.0);
  return std::sqrt((along - apothem_) * (along - apothem_) + beyond * beyond);
}

double ProbeDistance::operator()(const Vec3& p) const {
  const Vec3 from_entry = p - pose_.entry();
  const double t = from_entry.dot(pose_.axis());
  switch (pose_.shape()) {
    case ProbeShape::capsule: {
      const double s = std::clamp(t, 0.0, pose_.length());
      return (from_entry - s * pose_.axis()).norm() - pose_.radius();
    }
    case ProbeShape::cylinder:
      return extruded_distance((from_entry - t * pose_.axis()).norm() - pose_.radius(), t,
                               pose_.length());
    case ProbeShape::prism: {
      const Vec3 radial = from_entry - t * pose_.axis();
      return extruded_distance(polygon_distance(radial.dot(u_), radial.dot(v_)), t, pose_.length());
    }
  }
  return 0.0;
}

double probe_signed_distance(const ProbePose& pose, const Vec3& p) {
  return ProbeDistance(pose)(p);
}

std::vector<Vec3> sweep_tips(const std::vector<Vec3>& control_points, double spacing) {
  // |C'(u)| <= d max_i |P_i+1 - P_i| (the derivative is d times the Bézier
  // curve of the differences), so tips that far apart in u are close enough.
  const double degree = double(control_points.size()) - 1.0;
  double longest = 0.0;
  for (std::size_t i = 1; i < control_points.size(); ++i)
    longest = std::max(longest, (control_points[i] - control_points[i - 1]).norm());
  const double wanted = std::ceil(degree * longest / std::max(spacing, 1e-9)) + 1.0;
  const int count = static_cast<int>(std::clamp(wanted, 2.0, double(kMaxSweepTips)));
  std::vector<Vec3> tips(count);
  for (int i = 0; i < count; ++i) tips[i] = bezier_point(control_points, double(i) / (count - 1));
  tips.front() = control_points.front();
  tips.back() = control_points.back();
  return tips;
}

double default_sweep_cell(const ProbeSpec& probe) { return probe.radius / 5.0; }

}  // namespace mirsplan

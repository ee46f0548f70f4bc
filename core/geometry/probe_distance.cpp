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

// atan2(y, x) in [0, 2π), to about 1e-5 rad (a minimax polynomial of atan
// on [-1, 1]): enough to find a wedge of the polygon to within one.
double approximate_angle(double x, double y) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (big == 0) return 0;
  const double z = std::min(ax, ay) / big, z2 = z * z;
  double a =
      z * (0.99997726 +
           z2 * (-0.33262347 +
                 z2 * (0.19354346 + z2 * (-0.11643287 + z2 * (0.05265332 + z2 * -0.01172120)))));
  if (ay > ax) a = M_PI / 2 - a;
  if (x < 0) a = M_PI - a;
  if (y < 0) a = 2 * M_PI - a;
  return a;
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
// The wedge is the one whose midpoint direction is nearest in angle (the
// largest dot product); an approximate angle narrows it to three.
double ProbeDistance::polygon_distance(double x, double y) const {
  const int guess = static_cast<int>(approximate_angle(x, y) / wedge_);
  int k = 0;
  double along = -INFINITY;
  for (int d = -1; d <= 1; ++d) {
    const int c = (guess + d + sides_) % sides_;
    const double a = x * mid_cos_[c] + y * mid_sin_[c];
    if (a > along) along = a, k = c;
  }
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
  // curve of the differences), so tips this far apart in u are close enough.
  const double degree = double(control_points.size()) - 1.0;
  double longest = 0.0;
  for (std::size_t i = 1; i < control_points.size(); ++i)
    longest = std::max(longest, (control_points[i] - control_points[i - 1]).norm());
  const double wanted = std::ceil(degree * longest / std::max(spacing, 1e-9)) + 1.0;
  const int count = static_cast<int>(std::clamp(wanted, 2.0, double(kMaxSweepTips)));
  std::vector<Vec3> dense(count);
  for (int i = 0; i < count; ++i) dense[i] = bezier_point(control_points, double(i) / (count - 1));
  dense.front() = control_points.front();
  dense.back() = control_points.back();
  // The bound is loose where the curve is slow: keep a tip only when the
  // next one would be too far from the last kept.
  std::vector<Vec3> tips{dense.front()};
  for (int i = 1; i + 1 < count; ++i)
    if ((dense[i + 1] - tips.back()).norm() > spacing) tips.push_back(dense[i]);
  tips.push_back(dense.back());
  return tips;
}

double default_sweep_cell(const ProbeSpec& probe) { return probe.radius / 5.0; }

double sweep_cell(const ProbeSpec& probe, const Vec3& entry, const std::vector<Vec3>& tips,
                  double max_triangles) {
  constexpr double kTrianglesPerSquareCell = 9.0;  // measured: 8.6 on a plan, 8.7 on a cylinder
  double fan = 0.0, longest = 0.0;
  for (std::size_t i = 0; i < tips.size(); ++i) {
    longest = std::max(longest, (tips[i] - entry).norm());
    if (i + 1 < tips.size()) fan += 0.5 * (tips[i] - entry).cross(tips[i + 1] - entry).norm();
  }
  const double area = 2.0 * fan + 2.0 * M_PI * probe.radius * longest;
  return std::max(default_sweep_cell(probe),
                  std::sqrt(kTrianglesPerSquareCell * area / std::max(max_triangles, 1.0)));
}

}  // namespace mirsplan

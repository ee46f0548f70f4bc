#include "clients/cli/bench/pd_baseline.h"

#include <algorithm>

#include <ccd/ccd.h>

#include <mirsplan/bezier.h>
#include <mirsplan/random.h>

namespace mirsplan::bench {
namespace {

// The glue a user of libccd writes, the same as the core's libccd engine's
// (core/engines/ccd_adapter.h, private to the core): vector conversion and
// the probe's support and centre, libccd handing each callback its object.
Vec3 to_vec(const ccd_vec3_t* v) { return Vec3(v->v[0], v->v[1], v->v[2]); }

void to_ccd(const Vec3& p, ccd_vec3_t* v) {
  v->v[0] = p.x();
  v->v[1] = p.y();
  v->v[2] = p.z();
}

void probe_support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  to_ccd(static_cast<const ProbePose*>(object)->support(to_vec(dir)), out);
}

void probe_center(const void* object, ccd_vec3_t* out) {
  to_ccd(static_cast<const ProbePose*>(object)->center(), out);
}

struct PointCloud {
  const std::vector<Vec3>& points;
  const Vec3& center;
};

// Brute force: every raw point, every call.
void cloud_support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& points = static_cast<const PointCloud*>(object)->points;
  const Vec3 d = to_vec(dir);
  std::size_t best = 0;
  double best_value = d.dot(points[0]);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double value = d.dot(points[i]);
    if (value > best_value) best_value = value, best = i;
  }
  to_ccd(points[best], out);
}

void cloud_center(const void* object, ccd_vec3_t* out) {
  to_ccd(static_cast<const PointCloud*>(object)->center, out);
}

ccd_t make_ccd() {
  ccd_t ccd;
  CCD_INIT(&ccd);  // libccd's default tolerances
  ccd.support1 = probe_support;
  ccd.support2 = cloud_support;
  ccd.center1 = probe_center;
  ccd.center2 = cloud_center;
  ccd.max_iterations = kBaselineMaxIterations;
  return ccd;
}

}  // namespace

std::vector<std::vector<Vec3>> random_trajectories(const PlanRequest& request, int count,
                                                   std::uint64_t seed) {
  Random random(seed);
  const BezierSampler sampler(kTrajectoryDegree, kTrajectorySteps);
  const Box& box = request.bounding_box;
  std::vector<std::vector<Vec3>> trajectories(static_cast<std::size_t>(std::max(count, 0)));
  for (auto& tips : trajectories) {
    std::vector<Vec3> control_points{request.start};
    for (int j = 1; j < kTrajectoryDegree; ++j) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = random.uniform(box.min[k], box.max[k]);
      control_points.push_back(p);
    }
    control_points.push_back(request.goal);
    sampler.sample(control_points, &tips);
  }
  return trajectories;
}

PlainCcdBaseline::PlainCcdBaseline(const SceneSpec& spec, const ProbeSpec& probe,
                                   const Vec3& entry_point)
    : probe_(probe), entry_point_(entry_point) {
  for (const ObjectSpec& object : spec.objects) {
    RawObject raw{object.stiffness, {}};
    for (const PartSpec& part : object.parts) {
      Vec3 center = Vec3::Zero();
      for (const Vec3& p : part.points) center += p;
      if (!part.points.empty()) center /= static_cast<double>(part.points.size());
      raw.parts.push_back({part.points, center});
    }
    objects_.push_back(std::move(raw));
  }
}

double PlainCcdBaseline::depth(const ProbePose& probe, const RawPart& part) const {
  static const ccd_t ccd = make_ccd();
  if (part.points.empty()) return 0.0;
  const PointCloud cloud{part.points, part.center};
  ccd_real_t depth = 0.0;
  ccd_vec3_t dir, pos;
  if (ccdGJKPenetration(&probe, &cloud, &ccd, &depth, &dir, &pos) != 0) return 0.0;
  return depth > 0.0 ? depth : 0.0;
}

double PlainCcdBaseline::penetration_depth(const ProbePose& probe, int object, int part) const {
  return depth(probe, objects_.at(object).parts.at(part));
}

double PlainCcdBaseline::pose_cost(const Vec3& tip) const {
  const ProbePose pose(probe_, entry_point_, tip);
  double total = 0.0;
  for (const RawObject& object : objects_) {
    double deepest = 0.0;
    for (const RawPart& part : object.parts) deepest = std::max(deepest, depth(pose, part));
    total += object.stiffness * deepest;
  }
  return total;
}

double PlainCcdBaseline::trajectory_cost(const std::vector<Vec3>& tips) const {
  double g = 0.0;
  for (const Vec3& tip : tips) g += pose_cost(tip);
  return g;
}

}  // namespace mirsplan::bench

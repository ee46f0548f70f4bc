#include "core/cost.h"

#include <algorithm>

namespace mirsplan {

CostFunction::CostFunction(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
                           const PenetrationEngine& engine)
    : scene_(scene), probe_(probe), entry_point_(entry_point), engine_(engine) {}

double CostFunction::pose_cost(const Vec3& tip, double* pd_by_object) const {
  const ProbePose pose(probe_, entry_point_, tip);
  const Box probe_bounds = pose.bounds();
  double total = 0.0;
  const auto& objects = scene_.objects();
  for (std::size_t o = 0; o < objects.size(); ++o) {
    double deepest = 0.0;  // PD_o: the deepest of the object's parts
    if (probe_bounds.overlaps(objects[o].bounds))
      for (const Part& part : objects[o].parts)
        deepest = std::max(deepest, engine_.penetration_depth(pose, part).depth);
    if (pd_by_object) pd_by_object[o] = deepest;
    total += objects[o].stiffness * deepest;  // paper eq. 3
  }
  return total;
}

double CostFunction::trajectory_cost(const std::vector<Vec3>& tips) const {
  double g = 0.0;  // paper eq. 8
  for (const Vec3& tip : tips) g += pose_cost(tip);
  return g;
}

TraceSample CostFunction::trace_sample(const Vec3& tip) const {
  TraceSample sample;
  sample.tip = tip;
  sample.pd_by_object.assign(scene_.objects().size(), 0.0);
  sample.pd = pose_cost(tip, sample.pd_by_object.data());
  return sample;
}

}  // namespace mirsplan

#include "core/cost.h"

#include <algorithm>

#include "core/clearance.h"

namespace mirsplan {
namespace {

// d(depth)/dT for a contact of signed depth `depth` (negative: a clearance)
// whose separating direction is n: the part touches at its support point b in
// direction n, so the probe's contact point is b - depth n, at axial fraction s.
Vec3 contact_gradient(const ProbePose& pose, const Part& part, const Vec3& n, double depth) {
  const Vec3 b = part.hull.support(n);
  const Vec3 witness = b - depth * n;
  const double s = std::clamp((witness - pose.entry()).dot(pose.axis()) / pose.length(), 0.0, 1.0);
  return -s * n;
}

}  // namespace

CostFunction::CostFunction(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
                           const PenetrationEngine& engine)
    : scene_(scene), probe_(probe), entry_point_(entry_point), engine_(engine) {}

CostFunction::Contact CostFunction::deepest_contact(const ProbePose& pose, const Object& object) const {
  Contact deepest;
  // Inline box test: with hundreds of objects this runs once per object per pose.
  const Box& probe = pose.bounds();
  for (int k = 0; k < 3; ++k)
    if (probe.min[k] > object.bounds.max[k] || object.bounds.min[k] > probe.max[k]) return deepest;
  for (const Part& part : object.parts) {
    // A part that cannot beat the deepest so far may stop once that is proved.
    const PenetrationResult r = engine_.penetration_depth_above(pose, part, deepest.depth);
    if (r.depth > deepest.depth) deepest = {r.depth, r.normal, &part};
  }
  return deepest;
}

double CostFunction::pose_cost(const Vec3& tip, double* pd_by_object) const {
  const ProbePose pose(probe_, entry_point_, tip);
  double total = 0.0;
  const auto& objects = scene_.objects();
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const double deepest = deepest_contact(pose, objects[o]).depth;  // PD_o
    if (pd_by_object) pd_by_object[o] = deepest;
    total += objects[o].stiffness * deepest;  // paper eq. 3
  }
  return total;
}

PoseTerms CostFunction::pose_terms(const Vec3& tip, double safety_margin) const {
  const ProbePose pose(probe_, entry_point_, tip);
  PoseTerms terms;
  if (pose.length() <= 0.0) {  // the tip at the entry point: no axis to move along
    terms.pd = pose_cost(tip);
    return terms;
  }
  for (const Object& object : scene_.objects()) {
    const Contact contact = deepest_contact(pose, object);
    if (contact.part) {
      terms.pd += object.stiffness * contact.depth;
      terms.margin += object.stiffness * safety_margin;
      terms.gradient += object.stiffness * contact_gradient(pose, *contact.part, contact.normal, contact.depth);
      continue;
    }
    if (safety_margin <= 0.0) continue;
    // Not penetrated: the nearest part within the margin sets the term.
    std::optional<Clearance> nearest;
    const Part* nearest_part = nullptr;
    for (const Part& part : object.parts) {
      const auto c = clearance_below(pose, part, nearest ? nearest->distance : safety_margin);
      if (c) nearest = c, nearest_part = &part;
    }
    if (!nearest) continue;
    terms.margin += object.stiffness * (safety_margin - nearest->distance);
    if (nearest->distance > 0.0)  // d(m - c)/dT: the signed depth here is -c
      terms.gradient += object.stiffness *
                        contact_gradient(pose, *nearest_part, nearest->direction, -nearest->distance);
  }
  return terms;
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

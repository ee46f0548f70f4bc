#include <algorithm>

#include <mirsplan/cost.h>

#include "narrow_phase/clearance.h"

namespace mirsplan {
namespace {

// d(depth)/dT for a contact of signed depth `depth` (negative: a clearance)
// whose separating direction is n: a contact point at axial fraction s moves
// by s dT, so the gradient is -s n. The part touches at its support point b
// in n, so the probe's contact point is b - depth n. On a hull of dense
// surface points b is nearly unique; on a large flat face it is one of the
// face's vertices. (Taking the probe's own support in -n for pushes along the
// axis was measured: it made the kidney approach's plans worse in 5 of 15
// cells, so the smooth estimate stays.)
Vec3 contact_gradient(const ProbePose& pose, const Part& part, const Vec3& n, double depth) {
  const Vec3 witness = part.hull.support(n) - depth * n;
  const double s = std::clamp((witness - pose.entry()).dot(pose.axis()) / pose.length(), 0.0, 1.0);
  return -s * n;
}

}  // namespace

CostFunction::CostFunction(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
                           const PenetrationEngine& engine)
    : scene_(scene), probe_(probe), entry_point_(entry_point), engine_(engine) {}

namespace {

// Per-thread scratch: every entry is zero between calls, so a call clears
// only what it listed, not one entry per object of the scene.
class ScratchContacts {
 public:
  explicit ScratchContacts(std::size_t objects) : c_(storage()) {
    if (c_.by_object.size() != objects) c_.by_object.assign(objects, {});
  }
  ~ScratchContacts() {
    for (int o : c_.listed) c_.by_object[o] = {};
    c_.listed.clear();
  }
  CostFunction::Contacts& get() { return c_; }

 private:
  static CostFunction::Contacts& storage() {
    thread_local CostFunction::Contacts contacts;
    return contacts;
  }
  CostFunction::Contacts& c_;
};

CostFunction::Contact& listed(CostFunction::Contacts& c, int object) {
  CostFunction::Contact& contact = c.by_object[object];
  if (!contact.listed) contact.listed = true, c.listed.push_back(object);
  return contact;
}

// A part near the probe, and bounds on how deep the probe can be in it: the
// bounding sphere's orders the parts (the likeliest deepest first, and ties
// between equally deep parts go as they always went), the tighter one skips them.
struct Candidate {
  PartRef ref;
  double sphere_bound;
  double bound;
};

// Any translation that separates the probe from the part bounds its
// penetration depth (paper eq. 2). Three are cheap: pushing the part's
// bounding sphere off the axis (`sphere`), and sliding the probe across its
// axis, towards or away from the part's centre, until the part's support
// plane in that direction clears it (the probe reaches at most `radius`
// across its axis). A bound of 0 or less proves them apart without the exact
// engine: most of a tube's many small parts beside the probe cost one
// support query each.
double depth_bound(const ProbePose& pose, const Part& part, double sphere) {
  if (sphere <= 0.0) return sphere;
  const Vec3 off = part.center - pose.entry();
  Vec3 n = off - off.dot(pose.axis()) * pose.axis();
  const double norm = n.norm();
  if (norm < 1e-9 * (1.0 + part.radius)) return sphere;
  n /= norm;
  const double across = n.dot(pose.entry());
  const double towards = across + pose.radius() - n.dot(part.hull.support(-n));
  if (towards <= 0.0) return towards;  // apart: the usual case, one query
  const double away = n.dot(part.hull.support(n)) - across + pose.radius();
  return std::min({sphere, towards, away});
}

// The likeliest deepest first, so the rest of an object's parts can often be
// skipped on their bound alone; ties keep the order found. The list is a few
// parts long: inserting in place beats a stable sort, which allocates a
// buffer on every call.
void insert_in_order(std::vector<Candidate>& near, const Candidate& k) {
  auto at = near.end();
  while (at != near.begin() && (at - 1)->sphere_bound < k.sphere_bound) --at;
  near.insert(at, k);
}

}  // namespace

void CostFunction::find_contacts(const ProbePose& pose, double safety_margin, Contacts& c) const {
  const auto& objects = scene_.objects();
  thread_local std::vector<Candidate> near;
  near.clear();
  scene_.broad_phase().visit_near_segment(
      pose.bounds(), pose.entry(), pose.tip(), pose.radius(), [&](const PartRef& ref) {
        const Part& part = objects[ref.object].parts[ref.part];
        const double sphere = part.radius + pose.radius() - pose.axis_distance(part.center);
        insert_in_order(near, {ref, sphere, depth_bound(pose, part, sphere)});
      });
  for (const Candidate& k : near) {
    Contact& contact = listed(c, k.ref.object);
    if (k.bound <= contact.depth) continue;  // cannot be deeper
    const Part& part = objects[k.ref.object].parts[k.ref.part];
    // A part that cannot beat the deepest so far may stop once that is proved.
    const PenetrationResult r = engine_.penetration_depth_above(pose, part, contact.depth);
    if (r.depth > contact.depth)
      contact.depth = r.depth, contact.normal = r.normal, contact.part = &part;
  }
  if (safety_margin > 0.0) {
    scene_.broad_phase().visit_near_segment(
        pose.bounds().grown(safety_margin), pose.entry(), pose.tip(), pose.radius() + safety_margin,
        [&](const PartRef& ref) {
          Contact& contact = listed(c, ref.object);
          if (contact.part) return;  // penetrated: the margin term is the whole margin
          const Part& part = objects[ref.object].parts[ref.part];
          const auto near =
              clearance_below(pose, part, contact.near ? contact.clearance : safety_margin);
          if (near)
            contact.clearance = near->distance, contact.direction = near->direction,
            contact.near = &part;
        });
  }
  std::sort(c.listed.begin(), c.listed.end());  // sums in object order, as over all objects
}

double CostFunction::pose_cost(const Vec3& tip, double* pd_by_object) const {
  const ProbePose pose(probe_, entry_point_, tip);
  const auto& objects = scene_.objects();
  ScratchContacts scratch(objects.size());
  Contacts& c = scratch.get();
  find_contacts(pose, 0.0, c);
  if (pd_by_object) std::fill(pd_by_object, pd_by_object + objects.size(), 0.0);
  double total = 0.0;
  for (int o : c.listed) {
    if (pd_by_object) pd_by_object[o] = c.by_object[o].depth;  // PD_o
    total += objects[o].stiffness * c.by_object[o].depth;      // paper eq. 3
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
  const auto& objects = scene_.objects();
  ScratchContacts scratch(objects.size());
  Contacts& c = scratch.get();
  find_contacts(pose, safety_margin, c);
  for (int o : c.listed) {
    const Contact& contact = c.by_object[o];
    const double e = objects[o].stiffness;
    if (contact.part) {
      terms.pd += e * contact.depth;
      terms.margin += e * safety_margin;
      terms.gradient += e * contact_gradient(pose, *contact.part, contact.normal, contact.depth);
    } else if (contact.near) {  // not penetrated, but nearer than the margin
      terms.margin += e * (safety_margin - contact.clearance);
      if (contact.clearance > 0.0)  // d(m - c)/dT: the signed depth here is -c
        terms.gradient +=
            e * contact_gradient(pose, *contact.near, contact.direction, -contact.clearance);
    }
  }
  return terms;
}

double CostFunction::trajectory_cost(const std::vector<Vec3>& tips) const {
  double g = 0.0;  // paper eq. 8
  for (const Vec3& tip : tips) g += pose_cost(tip);
  return g;
}

}  // namespace mirsplan

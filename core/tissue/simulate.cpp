#include "tissue/simulate.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "geometry/probe_distance.h"
#include "tissue/part_lattice.h"

namespace mirsplan {
namespace {

constexpr double kMetresPerMm = 1e-3;
// Rounds of the contact set a pose at most: hold the nodes inside the probe,
// relax, release the ones the tissue pulls off it, until nothing changes.
constexpr int kMaxContactRounds = 20;

// A part's lattice in the world: which nodes are anchored, which the probe holds.
struct PartBody {
  int object = 0;
  PartLattice lattice;
  std::unique_ptr<MassSpringBody> body;
  std::vector<bool> anchored, on_probe;
};

void check_options(const Scene& scene, const TissueOptions& o) {
  if (o.youngs_modulus.size() != scene.objects().size())
    throw std::invalid_argument("youngs_modulus: one a scene object");
  for (double e : o.youngs_modulus)
    if (!(e > 0) || !std::isfinite(e)) throw std::invalid_argument("youngs_modulus: each > 0");
  if (!(o.spacing > 0) || !std::isfinite(o.spacing)) throw std::invalid_argument("spacing: > 0");
  if (!(o.anchor_share > 0 && o.anchor_share < 1))
    throw std::invalid_argument("anchor_share: in (0, 1)");
}

// The body-centred cubic lattice with every spring k has, along its axes,
// Young's modulus 12/5 k / h and Poisson's ratio 1/5 (its elastic constants
// C11 = 8/3 k/h, C12 = C44 = 2/3 k/h: docs/model.md), so k = 5/12 E h.
double spring_constant(double youngs_modulus, double spacing_mm) {
  return 5.0 / 12.0 * youngs_modulus * spacing_mm * kMetresPerMm;
}

// entry_point in mm, as the part; the lattice is in metres (only the order of
// its nodes along the line counts).
void anchor(PartBody& p, const Part& part, const Vec3& entry_point, double share) {
  Vec3 a = part.center - entry_point;
  a = a.norm() > 0 ? a.normalized() : Vec3::UnitZ();
  double low = 1e300, high = -1e300;
  for (int i = 0; i < p.lattice.surface_nodes; ++i) {
    const double s = a.dot(p.lattice.network.nodes[i]);
    low = std::min(low, s), high = std::max(high, s);
  }
  const double from = high - share * (high - low);
  for (int i = 0; i < p.lattice.surface_nodes; ++i)
    if (a.dot(p.lattice.network.nodes[i]) >= from) {
      p.anchored[i] = true;
      p.body->hold(i, p.lattice.network.nodes[i]);
    }
}

// The signed distance's gradient at p (central differences): the surface's
// outward normal there.
Vec3 gradient(const ProbeDistance& distance, const Vec3& p) {
  constexpr double h = 1e-6;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e[k] = h;
    g[k] = (distance(p + e) - distance(p - e)) / (2 * h);
  }
  return g;
}

// The nearest point of the probe's surface to p (mm), by the signed
// distance's gradient: exact on the probe's faces, and the surface is reached
// in a step or two near its edges.
Vec3 onto_surface(const ProbeDistance& distance, Vec3 p) {
  for (int round = 0; round < 4; ++round) {
    const double d = distance(p);
    if (d >= 0) break;
    const Vec3 g = gradient(distance, p);
    if (g.norm() < 1e-12) break;
    p -= d * g.normalized();
  }
  return p;
}

// Where the probe's surface pushes a tissue point p (mm) that the move from
// the previous pose has swept it into. The probe pivots about the entry
// point, so its body point at the fraction f of its length moved by
// f (tip - previous tip); p is carried along that direction until it is on
// the surface (bisection to 1e-9 mm). Without a move, the nearest surface.
Vec3 pushed_out(const ProbeDistance& distance, const ProbePose& pose, const Vec3& previous_tip,
                const Vec3& p) {
  const double f = pose.length() > 0
                       ? std::clamp((p - pose.entry()).dot(pose.axis()) / pose.length(), 0.0, 1.0)
                       : 0.0;
  const Vec3 move = f * (pose.tip() - previous_tip);
  if (move.norm() < 1e-9) return onto_surface(distance, p);
  const Vec3 along = move.normalized();
  double inside = 0, outside = pose.radius() / 8;
  while (distance(p + outside * along) < 0) {
    inside = outside, outside *= 2;
    if (outside > 4 * (pose.length() + pose.radius())) return onto_surface(distance, p);
  }
  while (outside - inside > 1e-9) {
    const double middle = 0.5 * (inside + outside);
    (distance(p + middle * along) < 0 ? inside : outside) = middle;
  }
  return p + outside * along;
}

// One round of the contact set: a free node inside the probe is put on its
// surface and held; a held one is put back on the surface if the probe has
// moved into it, and let go if the probe has moved off it or the tissue pulls
// it off the surface. True if any changed.
bool update_contacts(PartBody& p, const ProbeDistance& distance, const ProbePose& pose,
                     const Vec3& previous_tip) {
  constexpr double on = 1e-6;  // mm: a node this near the surface is on it
  bool changed = false;
  for (int i = 0; i < p.body->node_count(); ++i) {
    if (p.anchored[i]) continue;
    const Vec3 x = p.body->position(i) / kMetresPerMm;
    const double d = distance(x);
    if (d < -on) {
      p.body->hold(i, kMetresPerMm * pushed_out(distance, pose, previous_tip, x));
      p.on_probe[i] = changed = true;
    } else if (p.on_probe[i] &&
               (d > on || p.body->spring_force(i).dot(gradient(distance, x)) > 0)) {
      p.body->release(i);
      p.on_probe[i] = false;
      changed = true;
    }
  }
  return changed;
}

void measure(const PartBody& p, ObjectLoad& load, Vec3& force) {
  const auto& rest = p.lattice.network.nodes;
  for (int i = 0; i < p.body->node_count(); ++i) {
    load.max_displacement =
        std::max(load.max_displacement, (p.body->position(i) - rest[i]).norm() / kMetresPerMm);
    if (p.on_probe[i]) force += p.body->spring_force(i), ++load.contact_nodes;
  }
  load.max_strain = std::max(load.max_strain, p.body->max_strain());
  load.energy += 1e3 * p.body->elastic_energy();
}

}  // namespace

TissueResult simulate_tissue(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
                             const std::vector<Vec3>& tips, const TissueOptions& options) {
  check_options(scene, options);
  // Only the parts some pose reaches get a lattice; the rest stay at rest.
  Box reach = Box::empty();
  for (const Vec3& tip : tips) reach.extend(ProbePose(probe, entry_point, tip).bounds());
  std::vector<PartBody> bodies;
  for (std::size_t o = 0; o < scene.objects().size(); ++o)
    for (const Part& part : scene.objects()[o].parts) {
      if (!reach.overlaps(part.bounds)) continue;
      PartBody p;
      p.object = static_cast<int>(o);
      p.lattice = build_part_lattice(part.hull, options.spacing,
                                     spring_constant(options.youngs_modulus[o], options.spacing));
      p.body = std::make_unique<MassSpringBody>(p.lattice.network);
      p.anchored.assign(p.body->node_count(), false);
      p.on_probe.assign(p.body->node_count(), false);
      anchor(p, part, entry_point, options.anchor_share);
      bodies.push_back(std::move(p));
    }
  RelaxOptions relax;
  relax.tolerance = options.tolerance;
  relax.max_steps = options.max_steps;
  TissueResult result;
  Vec3 previous_tip = entry_point;  // the probe comes in along its first axis
  for (const Vec3& tip : tips) {
    const ProbePose pose(probe, entry_point, tip);
    const ProbeDistance distance(pose);
    PoseLoad load;
    load.tip = tip;
    load.by_object.assign(scene.objects().size(), ObjectLoad{});
    for (PartBody& p : bodies) {
      int round = 0;
      for (; round < kMaxContactRounds; ++round) {
        if (!update_contacts(p, distance, pose, previous_tip) && round > 0) break;
        const RelaxReport r = p.body->relax(relax);
        load.steps += r.steps;
        load.converged = load.converged && r.converged;
      }
      // Every round changed the contact set: the last is not known to be settled.
      if (round == kMaxContactRounds) load.converged = false;
      measure(p, load.by_object[p.object], load.force);
    }
    result.poses.push_back(std::move(load));
    previous_tip = tip;
  }
  return result;
}

}  // namespace mirsplan

#include "narrow_phase/clearance.h"

#include "engines/engines.h"
#include "narrow_phase/gjk.h"
#include "narrow_phase/minkowski.h"

namespace mirsplan {
namespace {

template <class ProbeSide>
GjkResult separation(const ProbeSide& probe_side, const ProbePose& probe, const Part& part) {
  const HullSupport hull(part.hull);
  const double scale = probe.length() + probe.radius() + 2.0 * part.radius + 1.0;
  return gjk(minkowski_difference(probe_side, hull), GjkMode::distance, scale);
}

}  // namespace

std::optional<Clearance> clearance_below(const ProbePose& probe, const Part& part, double limit) {
  if (!may_overlap(probe, part, limit)) return std::nullopt;
  // The capsule is its axis grown by the radius: its distance is the axis's less r.
  const bool capsule = probe.shape() == ProbeShape::capsule;
  const GjkResult g = capsule ? separation(ProbeAxisSupport{probe}, probe, part)
                              : separation(ProbeSupport{probe}, probe, part);
  const double distance = capsule ? g.distance - probe.radius() : g.distance;
  if (g.intersecting || distance <= 0.0) return Clearance{};
  if (distance >= limit) return std::nullopt;
  // D's nearest point is (probe point - part point): moving the probe along it separates more.
  return Clearance{distance, g.closest / g.distance};
}

}  // namespace mirsplan

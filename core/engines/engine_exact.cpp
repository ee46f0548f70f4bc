// The default engine: own GJK (early-out) + EPA with a correct horizon
// expansion. libccd's GJK is not used here because EPA needs GJK's final
// simplex, which ccdGJKIntersect does not hand back.
#include <cmath>
#include <limits>

#include "engines/engines.h"
#include "narrow_phase/epa.h"
#include "narrow_phase/gjk.h"
#include "narrow_phase/minkowski.h"
#include "narrow_phase/separation_cache.h"

namespace mirsplan {
namespace {

constexpr double kPolytopeTolerance = 1e-10;  // mm: D is a polytope, EPA ends on its facet
constexpr double kCurvedTolerance = 1e-7;     // mm: the cylinder's D is curved
constexpr int kPolytopeIterations = 2000;
constexpr int kCurvedIterations = 400;

double problem_scale(const ProbePose& probe, const Part& part) {
  return probe.length() + probe.radius() + 2.0 * part.radius + 1.0;
}

template <class ProbeSide>
PenetrationResult depth_by_epa(const ProbeSide& probe_side, const HullSupport& hull, double scale,
                               double tolerance, int iterations, double floor) {
  const auto difference = minkowski_difference(probe_side, hull);
  PenetrationResult result;
  // One cache per probe side (prism, cylinder, capsule axis), keyed by hull.
  thread_local SeparationCache separations;
  const void* key = &hull.hull();
  if (const Vec3* v = separations.find(key)) {
    // D lies beyond the plane v.x = v.w > 0 (with a margin far above GJK's
    // touching tolerance): disjoint, PD = 0, exactly what GJK would find.
    if (v->dot(difference(-*v)) > 1e-9 * scale) return result;
  }
  const GjkResult g = gjk(difference, GjkMode::intersection, scale);
  if (!g.intersecting) {
    const double n = g.separating.norm();
    if (n > 0.0) separations.store(key, g.separating / n);
    return result;
  }
  separations.forget(key);
  thread_local EpaPolytope polytope;
  const EpaResult e = epa(difference, g.simplex, scale, tolerance, iterations, polytope, floor);
  result.intersecting = true;
  result.depth = e.ok ? e.depth : 0.0;
  // Moving the probe by -depth * n puts the origin on D's boundary.
  result.normal = -e.normal;
  return result;
}

// The capsule is its axis segment grown by the radius r, so with d the
// segment's distance to the hull: PD = r - d when d > 0, and PD = r + (the
// segment's own depth) when the segment enters the hull. Exact either way.
PenetrationResult capsule_depth(const ProbePose& probe, const Part& part, double scale,
                                double floor) {
  const ProbeAxisSupport axis{probe};
  const HullSupport hull(part.hull);
  const auto difference = minkowski_difference(axis, hull);
  const GjkResult g = gjk(difference, GjkMode::distance, scale);
  PenetrationResult result;
  if (!g.intersecting && g.distance > 0.0) {
    if (g.distance >= probe.radius()) return result;
    result.intersecting = true;
    result.depth = probe.radius() - g.distance;
    // D's nearest point is (segment point - hull point): moving the probe along it separates.
    result.normal = g.closest / g.distance;
    return result;
  }
  result = depth_by_epa(axis, hull, scale, kPolytopeTolerance, kPolytopeIterations,
                        floor - probe.radius());
  result.intersecting = true;
  result.depth += probe.radius();
  return result;
}

class ExactEngine final : public PenetrationEngine {
 public:
  const char* name() const override { return "exact"; }
  bool exact() const override { return true; }
  PenetrationResult penetration_depth(const ProbePose& probe, const Part& part) const override {
    return penetration_depth_above(probe, part, -std::numeric_limits<double>::infinity());
  }
  PenetrationResult penetration_depth_above(const ProbePose& probe, const Part& part,
                                            double floor) const override {
    if (!may_overlap(probe, part)) return {};
    const double scale = problem_scale(probe, part);
    const HullSupport hull(part.hull);
    switch (probe.shape()) {
      case ProbeShape::prism:
        return depth_by_epa(PrismSupport{probe}, hull, scale, kPolytopeTolerance,
                            kPolytopeIterations, floor);
      case ProbeShape::cylinder:
        return depth_by_epa(ProbeSupport{probe}, hull, scale, kCurvedTolerance, kCurvedIterations,
                            floor);
      case ProbeShape::capsule:
        return capsule_depth(probe, part, scale, floor);
    }
    return {};
  }
};

}  // namespace

std::unique_ptr<PenetrationEngine> make_exact_engine() { return std::make_unique<ExactEngine>(); }

}  // namespace mirsplan

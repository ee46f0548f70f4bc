// Support mappings and the Minkowski difference D = A ⊖ B they span: the
// probe A overlaps part B exactly when the origin lies in D, and the
// penetration depth is the origin's distance to D's boundary (paper eq. 2).
#pragma once

#include <mirsplan/convex_hull.h>
#include <mirsplan/geometry.h>
#include <mirsplan/probe.h>

namespace mirsplan {

// A hull's support, warm-started from its previous answer: consecutive
// directions inside one GJK/EPA run are close, so the walk is short.
class HullSupport {
 public:
  explicit HullSupport(const ConvexHull& hull) : hull_(hull) {}
  const Vec3& operator()(const Vec3& d) const {
    hint_ = hull_.support_index(d, hint_);
    return hull_.vertices()[hint_];
  }
  Vec3 any_point() const { return hull_.vertices()[0]; }
  const ConvexHull& hull() const { return hull_; }

 private:
  const ConvexHull& hull_;
  mutable int hint_ = 0;
};

// The whole probe body (prism, cylinder or capsule).
struct ProbeSupport {
  const ProbePose& probe;
  Vec3 operator()(const Vec3& d) const { return probe.support(d); }
  Vec3 any_point() const { return probe.center(); }
};

// The prism only: the cap that d faces (by d . axis), then the best of that
// cap's vertices, half the scan of all of them.
struct PrismSupport {
  const ProbePose& probe;
  const Vec3& operator()(const Vec3& d) const {
    const int n = probe.vertex_count() / 2;
    const int cap = d.dot(probe.axis()) > 0.0 ? n : 0;
    int best = cap;
    double best_value = d.dot(probe.vertex(cap));
    for (int k = cap + 1; k < cap + n; ++k) {
      const double value = d.dot(probe.vertex(k));
      if (value > best_value) best_value = value, best = k;
    }
    return probe.vertex(best);
  }
  Vec3 any_point() const { return probe.center(); }
};

// The probe's axis segment only: the capsule is this segment grown by its radius.
struct ProbeAxisSupport {
  const ProbePose& probe;
  Vec3 operator()(const Vec3& d) const { return probe.segment_support(d); }
  Vec3 any_point() const { return probe.center(); }
};

template <class SupportA, class SupportB>
struct MinkowskiDifference {
  const SupportA& a;
  const SupportB& b;
  Vec3 operator()(const Vec3& d) const { return a(d) - b(-d); }
  Vec3 interior_direction() const { return a.any_point() - b.any_point(); }
};

template <class SupportA, class SupportB>
MinkowskiDifference<SupportA, SupportB> minkowski_difference(const SupportA& a, const SupportB& b) {
  return {a, b};
}

}  // namespace mirsplan

// EPA, the expanding polytope algorithm (van den Bergen 2001): grows a
// polytope inside D = A ⊖ B towards the face of D nearest the origin. For
// polytopes it ends on a facet of D, so the depth is exact to rounding.
#pragma once

#include <cmath>
#include <limits>

#include <mirsplan/geometry.h>

#include "narrow_phase/epa_polytope.h"
#include "narrow_phase/gjk_simplex.h"

namespace mirsplan {

struct EpaResult {
  bool ok = false;
  double depth = 0.0;
  Vec3 normal = Vec3::Zero();  // outward normal of D's nearest face (unit)
};

namespace detail {

// GJK may stop with fewer than 4 points when the origin lies on a lower
// dimensional piece of the simplex; add support points until it spans 3-D.
template <class Support>
bool complete_tetrahedron(const Support& support, Simplex s, double scale, Vec3 out[4]) {
  const double eps = 1e-10 * scale;
  if (s.size == 1) {
    for (int k = 0; k < 6 && s.size == 1; ++k) {
      const Vec3 p = support(Vec3::Unit(k / 2) * (k % 2 ? -1.0 : 1.0));
      if ((p - s.points[0]).norm() > eps) s.push(p);
    }
  }
  if (s.size == 2) {
    const Vec3 line = (s.points[1] - s.points[0]).normalized();
    int w = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(line[k]) < std::abs(line[w])) w = k;
    const Vec3 u = line.cross(Vec3::Unit(w)).normalized();
    const Vec3 v = line.cross(u);
    const Vec3 directions[6] = {u, -u, v, -v, u + v, -u - v};
    for (const Vec3& d : directions) {
      const Vec3 p = support(d);
      if ((p - s.points[0]).cross(line).norm() > eps) {
        s.push(p);
        break;
      }
    }
  }
  if (s.size == 3) {
    const Vec3 n = (s.points[1] - s.points[0]).cross(s.points[2] - s.points[0]).normalized();
    Vec3 p = support(n);
    if (std::abs(n.dot(p - s.points[0])) <= eps) p = support(-n);
    if (std::abs(n.dot(p - s.points[0])) <= eps) return false;
    s.push(p);
  }
  if (s.size != 4) return false;
  for (int i = 0; i < 4; ++i) out[i] = s.points[i];
  return true;
}

}  // namespace detail

// `simplex` is GJK's final simplex around the origin; `tolerance` (mm) the
// allowed gap between the face found and D's support in its direction. Once a
// support value proves depth < `floor` - 1e-9 mm, it stops and returns that value.
template <class Support>
EpaResult epa(const Support& support, const Simplex& simplex, double scale, double tolerance,
              int max_iterations, EpaPolytope& polytope,
              double floor = -std::numeric_limits<double>::infinity()) {
  EpaResult result;
  Vec3 tetrahedron[4];
  if (!detail::complete_tetrahedron(support, simplex, scale, tetrahedron)) return result;
  if (!polytope.reset(tetrahedron)) return result;
  // Every support value h_D(n) bounds the depth from above; keep the least.
  double upper = std::numeric_limits<double>::infinity();
  Vec3 upper_normal = Vec3::Zero();
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const int nearest = polytope.nearest_face();
    if (nearest < 0) break;
    const EpaFace face = polytope.face(nearest);
    const Vec3 w = support(face.normal);
    const double reach = face.normal.dot(w);
    if (reach < upper) upper = reach, upper_normal = face.normal;
    // The margin keeps the stop clear of rounding: a part stopped here is
    // truly shallower than `floor`, whatever order the parts come in.
    if (upper < floor - 1e-9) {
      result.ok = true;
      result.depth = std::max(0.0, upper);
      result.normal = upper_normal;
      return result;
    }
    // The depth lies between the nearest face (the polytope is inside D) and
    // the least support value seen (PD = min over n of h_D(n)).
    if (upper - face.distance <= tolerance) {
      result.ok = true;
      result.depth = std::max(0.0, face.distance);
      result.normal = face.normal;
      return result;
    }
    if (!polytope.expand(nearest, w)) break;
  }
  // Out of iterations or a degenerate mesh: the least upper bound is the
  // closest answer still guaranteed not to understate the depth.
  result.ok = std::isfinite(upper);
  result.depth = std::max(0.0, upper);
  result.normal = upper_normal;
  return result;
}

}  // namespace mirsplan

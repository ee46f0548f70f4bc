#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include <mirsplan/convex_hull.h>
#include <mirsplan/reference_depth.h>

#include "geometry/qhull_errors.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace mirsplan {
namespace {

// Only a polytope's vertices matter for the difference; the hull drops the
// rest so that |a|·|b| stays small. Degenerate input (flat, too few points)
// is kept as given: the difference may still span 3-D.
std::vector<Vec3> polytope_vertices(const std::vector<Vec3>& points) {
  try {
    return ConvexHull::build(points).vertices();
  } catch (const HullError&) {
    return points;
  }
}

}  // namespace

double reference_penetration_depth(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                   Vec3* normal) {
  if (normal) *normal = Vec3::Zero();
  if (a.empty() || b.empty())
    throw std::invalid_argument("reference_penetration_depth: empty polytope");
  const std::vector<Vec3> va = polytope_vertices(a);
  const std::vector<Vec3> vb = polytope_vertices(b);

  // D = A ⊖ B = hull{a_i - b_j}: A overlaps B exactly when the origin is in D,
  // and translating A by t translates D by t.
  std::vector<coordT> coords;
  coords.reserve(3 * va.size() * vb.size());
  for (const Vec3& p : va)
    for (const Vec3& q : vb)
      for (int k = 0; k < 3; ++k) coords.push_back(p[k] - q[k]);
  const int count = static_cast<int>(va.size() * vb.size());

  QhullErrorCapture errors;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors.file());
  char flags[] = "qhull";
  const int exit_code =
      qh_new_qhull(qh, 3, count, coords.data(), False, flags, nullptr, errors.file());
  // On every facet plane normal . x + offset = 0, < 0 inside; the origin's
  // signed distance to the plane (positive inside) is -offset.
  double nearest = std::numeric_limits<double>::infinity();
  Vec3 nearest_normal = Vec3::Zero();
  if (exit_code == 0) {
    facetT* facet;
    FORALLfacets {
      const double distance = -facet->offset;
      if (distance < nearest) {
        nearest = distance;
        nearest_normal = Vec3(facet->normal[0], facet->normal[1], facet->normal[2]);
      }
    }
  }
  const std::string message = errors.first_line();
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (exit_code != 0 || !(nearest < std::numeric_limits<double>::infinity()))
    throw std::runtime_error("reference_penetration_depth: hull of the difference failed: " +
                             message);

  if (!(nearest > 0.0)) return 0.0;  // the origin is outside D or on its boundary: no overlap
  // Moving A by -nearest * n puts the origin on the nearest facet of D.
  if (normal) *normal = -nearest_normal;
  return nearest;
}

}  // namespace mirsplan

#include "decomposition/part_hull.h"

#include "geometry/qhull_errors.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace mirsplan::decomposition {
namespace {

// Runs qhull on `points` and hands the result to `read` while it is alive.
template <typename Read>
bool with_qhull(const std::vector<Vec3>& points, Read read) {
  if (points.size() < 4) return false;
  std::vector<coordT> coords(points.size() * 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];
  QhullErrorCapture errors;
  qhT storage;
  qhT* qh = &storage;
  qh_zero(qh, errors.file());
  char flags[] = "qhull";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, flags,
                                nullptr, errors.file());
  if (code == 0) read(qh);
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return code == 0;
}

}  // namespace

std::optional<PartHull> part_hull(const std::vector<Vec3>& points) {
  PartHull hull;
  const bool ok = with_qhull(points, [&](qhT* qh) {
    vertexT* vertex;
    FORALLvertices hull.vertices.push_back(points[qh_pointid(qh, vertex->point)]);
    facetT* facet;
    FORALLfacets hull.planes.emplace_back(facet->normal[0], facet->normal[1], facet->normal[2],
                                          -facet->offset);
    qh_getarea(qh, qh->facet_list);
    hull.volume = qh->totvol;
  });
  if (!ok || !(hull.volume > 0)) return std::nullopt;
  return hull;
}

double hull_volume(const std::vector<Vec3>& points) {
  double volume = 0.0;
  with_qhull(points, [&](qhT* qh) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  });
  return volume;
}

}  // namespace mirsplan::decomposition

#include "decomposition/part_hull.h"

#include "geometry/qhull_run.h"

namespace mirsplan::decomposition {

std::optional<PartHull> part_hull(const std::vector<Vec3>& points) {
  PartHull hull;
  if (points.size() < 4) return std::nullopt;
  const bool ok = run_qhull(points, "qhull", [&](qhT* qh) {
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
  if (points.size() < 4) return 0.0;
  run_qhull(points, "qhull", [&](qhT* qh) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  });
  return volume;
}

}  // namespace mirsplan::decomposition

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <mirsplan/convex_hull.h>

#include "geometry/qhull_run.h"

namespace mirsplan {
namespace {

// Below this many vertices a linear scan beats walking the vertex graph.
constexpr std::size_t kBruteForceSupportLimit = 32;

void check_input(const std::vector<Vec3>& points) {
  if (points.size() < 4)
    throw HullError(std::to_string(points.size()) + " points, a part needs at least 4");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) throw HullError("point " + std::to_string(i) + " is not finite");
  // qhull's own precision handling accepts nearly flat input; reject the
  // truly degenerate cases ourselves with a message a user understands.
  const Vec3& p0 = points[0];
  std::size_t far = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - p0).squaredNorm() > (points[far] - p0).squaredNorm()) far = i;
  const Vec3 line = points[far] - p0;
  if (line.squaredNorm() == 0.0) throw HullError("all points coincide");
  std::size_t off_line = 0;
  double best_area = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double area = line.cross(points[i] - p0).squaredNorm();
    if (area > best_area) best_area = area, off_line = i;
  }
  const double scale = line.norm();
  if (std::sqrt(best_area) <= 1e-12 * scale * scale) throw HullError("all points are collinear");
  const Vec3 normal = line.cross(points[off_line] - p0).normalized();
  double thickness = 0.0;
  for (const Vec3& p : points) thickness = std::max(thickness, std::abs(normal.dot(p - p0)));
  if (thickness <= 1e-9 * scale) throw HullError("all points are coplanar");
}

}  // namespace

ConvexHull ConvexHull::build(const std::vector<Vec3>& points) {
  check_input(points);
  ConvexHull hull;
  // Qt: triangulated output, every facet has 3 vertices.
  std::string message;
  const bool built = run_qhull(
      points, "qhull Qt",
      [&](qhT* qh) {
        hull.vertices_.reserve(static_cast<std::size_t>(qh->num_vertices));
        hull.facets_.reserve(static_cast<std::size_t>(qh->num_facets));
        std::vector<int> hull_index(points.size(), -1);
        vertexT* vertex;
        FORALLvertices {
          const int id = qh_pointid(qh, vertex->point);
          hull_index[id] = static_cast<int>(hull.vertices_.size());
          hull.vertices_.push_back(points[id]);
        }
        facetT* facet;
        FORALLfacets {
          HullFacet f;
          f.normal = Vec3(facet->normal[0], facet->normal[1], facet->normal[2]);
          f.offset = -facet->offset;
          int k = 0;
          vertexT** vertexp;
          FOREACHvertex_(facet->vertices) {
            if (k < 3) f.vertices[k] = hull_index[qh_pointid(qh, vertex->point)];
            ++k;
          }
          if (k != 3) continue;  // cannot happen with Qt; be safe
          const Vec3& a = hull.vertices_[f.vertices[0]];
          const Vec3& b = hull.vertices_[f.vertices[1]];
          const Vec3& c = hull.vertices_[f.vertices[2]];
          if ((b - a).cross(c - a).dot(f.normal) < 0) std::swap(f.vertices[1], f.vertices[2]);
          hull.facets_.push_back(f);
        }
      },
      &message);
  if (!built) throw HullError("convex hull failed (points degenerate?): " + message);

  // Vertex adjacency from the triangle edges, and the volume by the divergence
  // theorem. The adjacency is filled in place (compressed rows): every edge
  // is met twice, once from each of its triangles, so each row is sorted and
  // its duplicates dropped.
  const std::size_t n = hull.vertices_.size();
  std::vector<int> row_start(n + 1, 0);
  for (const HullFacet& f : hull.facets_)
    for (int e = 0; e < 3; ++e) row_start[f.vertices[e] + 1] += 2;
  for (std::size_t i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
  std::vector<int> entries(static_cast<std::size_t>(row_start[n]));
  std::vector<int> fill(row_start.begin(), row_start.end() - 1);
  const Vec3 origin = hull.vertices_[0];
  for (const HullFacet& f : hull.facets_) {
    for (int e = 0; e < 3; ++e) {
      const int a = f.vertices[e], b = f.vertices[(e + 1) % 3];
      entries[fill[a]++] = b;
      entries[fill[b]++] = a;
    }
    const Vec3 a = hull.vertices_[f.vertices[0]] - origin;
    const Vec3 b = hull.vertices_[f.vertices[1]] - origin;
    const Vec3 c = hull.vertices_[f.vertices[2]] - origin;
    hull.volume_ += a.dot(b.cross(c)) / 6.0;
  }
  hull.neighbour_offsets_.reserve(n + 1);
  hull.neighbour_offsets_.push_back(0);
  hull.neighbours_.reserve(entries.size() / 2);
  for (std::size_t i = 0; i < n; ++i) {
    const auto begin = entries.begin() + row_start[i], end = entries.begin() + row_start[i + 1];
    std::sort(begin, end);
    hull.neighbours_.insert(hull.neighbours_.end(), begin, std::unique(begin, end));
    hull.neighbour_offsets_.push_back(static_cast<int>(hull.neighbours_.size()));
  }
  if (!(hull.volume_ > 0.0)) throw HullError("the points enclose no volume");
  hull.build_direction_cells();
  return hull;
}

int ConvexHull::climb(const Vec3& d, int current) const {
  double current_value = d.dot(vertices_[current]);
  for (;;) {
    int next = current;
    for (int k = neighbour_offsets_[current]; k < neighbour_offsets_[current + 1]; ++k) {
      const int n = neighbours_[k];
      const double value = d.dot(vertices_[n]);
      if (value > current_value) current_value = value, next = n;
    }
    if (next == current) return current;
    current = next;
  }
}

// Cell of the cube map that direction d falls in: the face of its largest
// component, then a KxK grid over the other two components divided by it.
int ConvexHull::cell_of(const Vec3& d) const {
  const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
  const int k = ax >= ay ? (ax >= az ? 0 : 2) : (ay >= az ? 1 : 2);
  const double a = k == 0 ? ax : (k == 1 ? ay : az);
  if (!(a > 0.0)) return 0;
  const int n = cells_per_side_;
  const double half = 0.5 * n, to_grid = half / a;
  const auto grid = [&](double x) {
    return std::clamp(static_cast<int>(x * to_grid + half), 0, n - 1);
  };
  const int face = 2 * k + (d[k] < 0.0 ? 1 : 0);
  return (face * n + grid(d[k == 2 ? 0 : k + 1])) * n + grid(d[k == 0 ? 2 : k - 1]);
}

void ConvexHull::build_direction_cells() {
  if (vertices_.size() <= kBruteForceSupportLimit) return;
  // About one cell per vertex keeps the climb from a cell's vertex to a
  // step or two at any hull size; the cap bounds the table (6 x 256^2).
  const double per_side = std::sqrt(static_cast<double>(vertices_.size()) / 6.0);
  cells_per_side_ = std::clamp(static_cast<int>(std::ceil(per_side)), 1, 256);
  const int n = cells_per_side_;
  cell_vertex_.assign(static_cast<std::size_t>(6 * n * n), 0);
  int previous = 0;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int k = face / 2;
        Vec3 d = Vec3::Zero();
        d[k] = face % 2 ? -1.0 : 1.0;
        d[(k + 1) % 3] = (2.0 * i + 1.0) / n - 1.0;
        d[(k + 2) % 3] = (2.0 * j + 1.0) / n - 1.0;
        previous = climb(d, previous);  // neighbouring cells have nearby answers
        cell_vertex_[(face * n + i) * n + j] = previous;
      }
}

std::size_t ConvexHull::memory_bytes() const {
  return vertices_.capacity() * sizeof(Vec3) + facets_.capacity() * sizeof(HullFacet) +
         (neighbour_offsets_.capacity() + neighbours_.capacity() + cell_vertex_.capacity()) *
             sizeof(int);
}

int ConvexHull::support_index(const Vec3& d, int hint) const {
  if (vertices_.size() <= kBruteForceSupportLimit) {
    int best = 0;
    double best_value = d.dot(vertices_[0]);
    for (std::size_t i = 1; i < vertices_.size(); ++i) {
      const double value = d.dot(vertices_[i]);
      if (value > best_value) best_value = value, best = static_cast<int>(i);
    }
    return best;
  }
  // The caller's hint (its previous answer) is often the answer again: one
  // look at its neighbours settles that. Otherwise start from whichever is
  // higher in d: the best neighbour found, or the cube map's vertex for d's cell.
  if (hint < 0 || hint >= static_cast<int>(vertices_.size()))
    return climb(d, cell_vertex_[cell_of(d)]);
  double hint_value = d.dot(vertices_[hint]);
  int next = hint;
  for (int k = neighbour_offsets_[hint]; k < neighbour_offsets_[hint + 1]; ++k) {
    const int n = neighbours_[k];
    const double value = d.dot(vertices_[n]);
    if (value > hint_value) hint_value = value, next = n;
  }
  if (next == hint) return hint;
  const int cell = cell_vertex_[cell_of(d)];
  return climb(d, d.dot(vertices_[cell]) > hint_value ? cell : next);
}

}  // namespace mirsplan

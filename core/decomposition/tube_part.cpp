#include "decomposition/tube_part.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "decomposition/cell_points.h"

namespace mirsplan::decomposition {
namespace {

// The inside voxel nearest p, behind the surface at p (normal: its outward
// normal there) so that a tube touching another gets its own voxels: among
// those within one voxel of the one holding p, else within two;
// solid.size() when there is none.
std::size_t nearest_inside(const VoxelSolid& solid, const Vec3& p, const Vec3& normal) {
  auto behind = [&](std::size_t v) {
    return solid.inside(v) && (solid.centre(v) - p).dot(normal) <= 0;
  };
  const std::size_t v = solid.nearest(p, 1, behind);
  return v != solid.size() ? v : solid.nearest(p, 2, behind);
}

// Offsets and values of a CSR table from (key, value) pairs, sorted and unique.
void to_table(std::vector<std::pair<std::size_t, int>>& pairs, std::size_t keys,
              std::vector<std::size_t>& offsets, std::vector<int>& values) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  offsets.assign(keys + 1, 0);
  for (const auto& p : pairs) ++offsets[p.first + 1];
  for (std::size_t k = 0; k < keys; ++k) offsets[k + 1] += offsets[k];
  values.reserve(pairs.size());
  for (const auto& p : pairs) values.push_back(p.second);
}

// Where segment (a, b) crosses the plane, from its endpoints in a fixed order
// so that both polygons on an edge get the same point.
Vec3 crossing_point(const Vec3& a, const Vec3& b, const HalfSpace& s) {
  const Vec3& p = lexicographic_less(a, b) ? a : b;
  const Vec3& q = lexicographic_less(a, b) ? b : a;
  const double dp = s.normal.dot(p) - s.offset, dq = s.normal.dot(q) - s.offset;
  return p + (dp / (dp - dq)) * (q - p);
}

// Triangle t clipped to the cell (Sutherland-Hodgman); empty when it misses.
void clip(const TriangleMesh& mesh, int t, const std::vector<HalfSpace>& cell,
          std::vector<Vec3>& polygon, std::vector<Vec3>& scratch) {
  polygon.clear();
  for (int k = 0; k < 3; ++k) polygon.push_back(mesh.vertices[mesh.triangles[t][k]]);
  for (const HalfSpace& s : cell) {
    scratch.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec3& a = polygon[k];
      const Vec3& b = polygon[(k + 1) % polygon.size()];
      const bool a_in = s.normal.dot(a) <= s.offset, b_in = s.normal.dot(b) <= s.offset;
      if (a_in) scratch.push_back(a);
      if (a_in != b_in) scratch.push_back(crossing_point(a, b, s));
    }
    std::swap(polygon, scratch);
    if (polygon.empty()) return;
  }
}

// The area of a planar polygon.
double polygon_area(const std::vector<Vec3>& polygon) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    sum += (polygon[k] - polygon[0]).cross(polygon[k + 1] - polygon[0]);
  return 0.5 * sum.norm();
}

}  // namespace

SurfaceIndex::SurfaceIndex(const TriangleMesh& mesh, const VoxelSolid& solid) : mesh_(mesh) {
  std::vector<std::pair<std::size_t, int>> at;
  std::vector<std::pair<std::size_t, int>> edges;  // (edge key, triangle)
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3& b = mesh.vertices[tri[1]];
    const Vec3& c = mesh.vertices[tri[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int steps = std::max(1, static_cast<int>(std::ceil(longest / (0.5 * solid.h()))));
    const Vec3 normal = (b - a).cross(c - a).normalized();
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const Vec3 p = a + (static_cast<double>(i) / steps) * (b - a) +
                       (static_cast<double>(j) / steps) * (c - a);
        const std::size_t v = nearest_inside(solid, p, normal);
        if (v != solid.size()) at.emplace_back(v, static_cast<int>(t));
      }
    Box box = Box::empty();
    box.extend(a), box.extend(b), box.extend(c);
    bounds_.push_back(box);
    home_.push_back(nearest_inside(solid, (a + b + c) / 3.0, normal));
    for (int e = 0; e < 3; ++e) {
      const auto u = static_cast<std::size_t>(std::min(tri[e], tri[(e + 1) % 3]));
      const auto w = static_cast<std::size_t>(std::max(tri[e], tri[(e + 1) % 3]));
      edges.emplace_back(u * n + w, static_cast<int>(t));
    }
  }
  to_table(at, solid.size(), at_offsets_, at_);
  // Triangles on one edge are neighbours (all of them, where the edge is not manifold).
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<std::size_t, int>> next;
  for (std::size_t first = 0; first < edges.size();) {
    std::size_t last = first;
    while (last < edges.size() && edges[last].first == edges[first].first) ++last;
    for (std::size_t x = first; x < last; ++x)
      for (std::size_t y = first; y < last; ++y)
        if (edges[x].second != edges[y].second)
          next.emplace_back(static_cast<std::size_t>(edges[x].second), edges[y].second);
    first = last;
  }
  to_table(next, mesh.triangles.size(), next_offsets_, next_);
}

std::optional<PartHull> tube_part(const SurfaceIndex& surface, const TubeNodes& nodes, int k,
                                  const std::vector<HalfSpace>& cell, double reach,
                                  const std::vector<Vec3>& extra, PartSurface& held,
                                  std::vector<unsigned>& seen, unsigned epoch) {
  std::vector<Vec3> points = extra, polygon, scratch;
  std::vector<int> queue;
  // A triangle seeds the part only if it belongs near the node: a sample at
  // the rim of one tube may fall to the voxels of another that touches it.
  std::vector<int> near = nodes.neighbours(k);
  for (std::size_t m = 0, first = near.size(); m < first; ++m)
    for (int j : nodes.neighbours(near[m])) near.push_back(j);
  near.push_back(k);
  std::sort(near.begin(), near.end());
  const std::size_t none = nodes.solid().size();
  auto belongs = [&](int t) {
    const std::size_t home = surface.home(t);
    return home != none && std::binary_search(near.begin(), near.end(), nodes.label(home));
  };
  // The part grows only over triangles near the node's voxels: where the
  // voxels lose a thin stretch of tube, its cell is open on that side.
  Box box = Box::empty();
  for (std::size_t v : nodes.nodes()[k].voxels) box.extend(nodes.solid().centre(v));
  const Vec3 margin = Vec3::Constant(reach);
  box = {box.min - margin, box.max + margin};
  auto passes_near = [&](int t) { return surface.bounds(t).overlaps(box); };
  auto add = [&](int t) {
    if (seen[t] == epoch) return;
    seen[t] = epoch;
    clip(surface.mesh(), t, cell, polygon, scratch);
    if (polygon.empty()) return;
    points.insert(points.end(), polygon.begin(), polygon.end());
    queue.push_back(t);
    held.emplace_back(t, polygon_area(polygon));
  };
  for (std::size_t v : nodes.nodes()[k].voxels)
    for (const int* t = surface.at_begin(v); t != surface.at_end(v); ++t)
      if (belongs(*t)) add(*t);
  for (std::size_t next = 0; next < queue.size(); ++next)
    for (const int* t = surface.next_begin(queue[next]); t != surface.next_end(queue[next]); ++t)
      if (seen[*t] != epoch && passes_near(*t)) add(*t);
  return part_hull(points);
}

}  // namespace mirsplan::decomposition

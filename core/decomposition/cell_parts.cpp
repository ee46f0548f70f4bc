#include "decomposition/cell_parts.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "decomposition/cell_points.h"

namespace mirsplan::decomposition {
namespace {

// Each set's root is its smallest member, whatever the order of the joins.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

struct Node {
  double lo, hi;
};

std::vector<Vec3> deduplicated(std::vector<Vec3> points) {
  std::sort(points.begin(), points.end(), lexicographic_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// The cell's triangles clipped to it: the corners of triangle k (its index in
// `triangles`) are points[begin[k] .. begin[k+1]), none when it misses the cell.
struct ClippedSurface {
  std::vector<Vec3> points;
  std::vector<int> begin;
  int count() const { return static_cast<int>(begin.size()) - 1; }
  bool meets_cell(int k) const { return begin[k + 1] > begin[k]; }
};

// Also sets local[triangles[k]] = k, for the intervals to name their triangles.
ClippedSurface clip_surface(const TriangleMesh& mesh, const std::vector<int>& triangles,
                            const Box& box, std::vector<int>& local) {
  const int t_count = static_cast<int>(triangles.size());
  ClippedSurface s;
  s.begin.assign(t_count + 1, 0);
  for (int k = 0; k < t_count; ++k) {
    s.begin[k] = static_cast<int>(s.points.size());
    clip_triangle(mesh, triangles[k], box, s.points);
    local[triangles[k]] = k;
  }
  s.begin[t_count] = static_cast<int>(s.points.size());
  return s;
}

// The organ on the measuring lines inside the cell: one node an interval,
// column by column, each column's nodes in increasing z.
struct CellIntervals {
  CellRange r;
  int width;
  std::vector<Node> nodes;
  std::vector<int> column_begin;          // column c's nodes: [column_begin[c], column_begin[c+1])
  std::vector<std::pair<int, int>> ends;  // (node, triangle's local index): ends on a triangle
  double length = 0;                      // of all the intervals
  // Column (i, j)'s nodes as [first, last).
  std::pair<int, int> column(int i, int j) const {
    const std::size_t c = static_cast<std::size_t>(j - r.j0) * width + (i - r.i0);
    return std::make_pair(column_begin[c], column_begin[c + 1]);
  }
};

CellIntervals measure_intervals(const ColumnGrid& grid, const CellRange& r,
                                const std::vector<int>& local) {
  CellIntervals out{r, r.i1 - r.i0, {}, {}, {}, 0};
  out.column_begin.assign(static_cast<std::size_t>(out.width) * (r.j1 - r.j0) + 1, 0);
  for (int j = r.j0; j < r.j1; ++j)
    for (int i = r.i0; i < r.i1; ++i) {
      out.column_begin[static_cast<std::size_t>(j - r.j0) * out.width + (i - r.i0)] =
          static_cast<int>(out.nodes.size());
      for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) {
        const double lo = std::max(v->lo, r.z0), hi = std::min(v->hi, r.z1);
        if (!(hi > lo)) continue;
        const int n = static_cast<int>(out.nodes.size());
        out.nodes.push_back({lo, hi});
        out.length += hi - lo;
        // An end cut by the cell's floor or ceiling is on no triangle.
        if (v->lo >= r.z0 && v->lo_triangle >= 0 && local[v->lo_triangle] >= 0)
          out.ends.emplace_back(n, local[v->lo_triangle]);
        if (v->hi <= r.z1 && v->hi_triangle >= 0 && local[v->hi_triangle] >= 0)
          out.ends.emplace_back(n, local[v->hi_triangle]);
      }
    }
  out.column_begin.back() = static_cast<int>(out.nodes.size());
  return out;
}

// Union-find ids: clipped triangle k is k, node n is t_count + n.
// Intervals on neighbouring lines that overlap in z are one piece of organ.
void join_neighbouring_columns(const CellIntervals& cell, int t_count, UnionFind& sets) {
  const auto& nodes = cell.nodes;
  auto join_overlapping = [&](std::pair<int, int> a, std::pair<int, int> b) {
    for (int p = a.first, q = b.first; p < a.second && q < b.second;) {
      if (std::min(nodes[p].hi, nodes[q].hi) > std::max(nodes[p].lo, nodes[q].lo))
        sets.join(t_count + p, t_count + q);
      nodes[p].hi < nodes[q].hi ? ++p : ++q;
    }
  };
  const CellRange& r = cell.r;
  for (int j = r.j0; j < r.j1; ++j)
    for (int i = r.i0; i < r.i1; ++i) {
      if (i > r.i0) join_overlapping(cell.column(i, j), cell.column(i - 1, j));
      if (j > r.j0) join_overlapping(cell.column(i, j), cell.column(i, j - 1));
    }
}

// Clipped triangles sharing a mesh edge are one piece of surface.
void join_shared_edges(const TriangleMesh& mesh, const std::vector<int>& triangles,
                       const ClippedSurface& surface, UnionFind& sets) {
  std::unordered_map<std::uint64_t, int> edge_owner;
  edge_owner.reserve(3 * triangles.size());
  for (int k = 0; k < surface.count(); ++k) {
    if (!surface.meets_cell(k)) continue;
    const auto& tri = mesh.triangles[triangles[k]];
    for (int e = 0; e < 3; ++e) {
      const auto a = static_cast<std::uint32_t>(std::min(tri[e], tri[(e + 1) % 3]));
      const auto b = static_cast<std::uint32_t>(std::max(tri[e], tri[(e + 1) % 3]));
      const auto [it, inserted] = edge_owner.emplace((std::uint64_t{a} << 32) | b, k);
      if (!inserted) sets.join(it->second, k);
    }
  }
}

// The joins of cell_parts.h: an interval with the triangles it ends on, with
// the intervals beside it, and triangles with their neighbours.
UnionFind connected_pieces(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const ClippedSurface& surface, const CellIntervals& cell) {
  const int t_count = surface.count();
  UnionFind sets(t_count + cell.nodes.size());
  for (const auto& [n, k] : cell.ends) sets.join(t_count + n, k);
  join_neighbouring_columns(cell, t_count, sets);
  join_shared_edges(mesh, triangles, surface, sets);
  return sets;
}

// The cell's corners inside the organ, each with the union-find id of the
// interval that ends on it (-1: none, and the cell is ambiguous).
struct OrganCorners {
  std::vector<std::pair<int, Vec3>> owned;
  bool ambiguous = false;
};

// A corner joins the interval that ends on it, on the line half a column in
// from the corner.
OrganCorners organ_corners(const ColumnGrid& grid, const Box& box, const CellIntervals& cell,
                           int t_count) {
  const CellRange& r = cell.r;
  OrganCorners out;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p(c & 1 ? box.max.x() : box.min.x(), c & 2 ? box.max.y() : box.min.y(),
                 c & 4 ? box.max.z() : box.min.z());
    if (!grid.contains(p)) continue;
    const auto [first, last] = cell.column(c & 1 ? r.i1 - 1 : r.i0, c & 2 ? r.j1 - 1 : r.j0);
    int owner = -1;
    for (int n = first; n < last; ++n)
      if ((c & 4) ? cell.nodes[n].hi == r.z1 : cell.nodes[n].lo == r.z0) owner = t_count + n;
    if (owner < 0) out.ambiguous = true;
    out.owned.emplace_back(owner, p);
  }
  return out;
}

// Every clipped corner and every organ corner of the cell: one hull of them
// covers the cell's organ whatever its pieces.
std::vector<Vec3> everything(const ClippedSurface& surface, const OrganCorners& corners) {
  std::vector<Vec3> all = surface.points;
  for (const auto& corner : corners.owned) all.push_back(corner.second);
  return all;
}

// One point set a piece, in the order their first member is met (intervals,
// triangles, corners); a piece has volume when an interval is in it.
struct Pieces {
  std::vector<std::vector<Vec3>> points;
  std::vector<bool> has_volume;
};

Pieces gather_pieces(UnionFind& sets, const ClippedSurface& surface, std::size_t node_count,
                     const OrganCorners& corners) {
  const int t_count = surface.count();
  Pieces out;
  std::unordered_map<int, std::size_t> piece_of_root;
  auto piece = [&](int id) -> std::size_t {
    const int root = sets.find(id);
    const auto [it, inserted] = piece_of_root.emplace(root, out.points.size());
    if (inserted) out.points.emplace_back(), out.has_volume.push_back(false);
    return it->second;
  };
  for (std::size_t n = 0; n < node_count; ++n)
    out.has_volume[piece(t_count + static_cast<int>(n))] = true;
  for (int k = 0; k < t_count; ++k)
    if (surface.meets_cell(k)) {
      auto& target = out.points[piece(k)];
      target.insert(target.end(), surface.points.begin() + surface.begin[k],
                    surface.points.begin() + surface.begin[k + 1]);
    }
  for (const auto& [owner, p] : corners.owned)
    if (owner >= 0) out.points[piece(owner)].push_back(p);
  return out;
}

// The point sets to take hulls of: the pieces with volume, each sliver of
// surface that no line meets (thinner than a column) added to the piece
// nearest to it; one set of everything when the pieces cannot be told apart.
std::vector<std::vector<Vec3>> solid_point_sets(Pieces pieces, const ClippedSurface& surface,
                                                const OrganCorners& corners) {
  std::vector<std::vector<Vec3>> solid;
  for (std::size_t k = 0; k < pieces.points.size(); ++k)
    if (pieces.has_volume[k] && !pieces.points[k].empty())
      solid.push_back(std::move(pieces.points[k]));
  if (corners.ambiguous || solid.empty()) {
    solid.clear();
    solid.push_back(everything(surface, corners));
    return solid;
  }
  for (std::size_t k = 0; k < pieces.points.size(); ++k) {
    if (pieces.has_volume[k] || pieces.points[k].empty()) continue;
    const Vec3& p = pieces.points[k].front();
    std::size_t nearest = 0;
    double best = INFINITY;
    for (std::size_t s = 0; s < solid.size(); ++s)
      for (const Vec3& q : solid[s])
        if ((q - p).squaredNorm() < best) best = (q - p).squaredNorm(), nearest = s;
    solid[nearest].insert(solid[nearest].end(), pieces.points[k].begin(), pieces.points[k].end());
  }
  return solid;
}

// One hull a set; when one of several sets spans no volume the pieces cannot
// be told apart, and the cell gets one hull of everything.
std::vector<PartHull> hulls_of(std::vector<std::vector<Vec3>> solid, const ClippedSurface& surface,
                               const OrganCorners& corners) {
  std::vector<PartHull> hulls;
  for (auto& set : solid) {
    auto hull = part_hull(deduplicated(std::move(set)));
    if (!hull) {
      if (solid.size() == 1) break;
      hulls.clear();
      if (auto whole = part_hull(deduplicated(everything(surface, corners))))
        hulls.push_back(std::move(*whole));
      break;
    }
    hulls.push_back(std::move(*hull));
  }
  return hulls;
}

}  // namespace

Box cell_box(const ColumnGrid& grid, const CellRange& r) {
  Box box;
  box.min = Vec3(grid.x_edge(r.i0), grid.y_edge(r.j0), r.z0);
  box.max = Vec3(grid.x_edge(r.i1), grid.y_edge(r.j1), r.z1);
  return box;
}

CellParts cell_parts(const TriangleMesh& mesh, const std::vector<int>& triangles,
                     const ColumnGrid& grid, const CellRange& r, std::vector<int>& local) {
  const Box box = cell_box(grid, r);
  const ClippedSurface surface = clip_surface(mesh, triangles, box, local);
  const CellIntervals cell = measure_intervals(grid, r, local);
  for (const int t : triangles) local[t] = -1;

  CellParts out;
  out.organ_volume = cell.length * grid.spacing() * grid.spacing();
  UnionFind sets = connected_pieces(mesh, triangles, surface, cell);
  const OrganCorners corners = organ_corners(grid, box, cell, surface.count());
  Pieces pieces = gather_pieces(sets, surface, cell.nodes.size(), corners);
  out.hulls = hulls_of(solid_point_sets(std::move(pieces), surface, corners), surface, corners);
  out.degenerate = out.hulls.empty() && out.organ_volume > 0;
  return out;
}

}  // namespace mirsplan::decomposition

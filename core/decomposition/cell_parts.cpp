#include "decomposition/cell_parts.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "decomposition/cell_points.h"

namespace mirsplan::decomposition {
namespace {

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
  const int t_count = static_cast<int>(triangles.size());

  // The clipped triangles: corners of triangle k are points[begin[k] .. begin[k+1]).
  std::vector<Vec3> points;
  std::vector<int> begin(t_count + 1, 0);
  for (int k = 0; k < t_count; ++k) {
    begin[k] = static_cast<int>(points.size());
    clip_triangle(mesh, triangles[k], box, points);
    local[triangles[k]] = k;
  }
  begin[t_count] = static_cast<int>(points.size());

  // Interval nodes, column by column; node n has union-find id t_count + n.
  const int width = r.i1 - r.i0;
  std::vector<Node> nodes;
  std::vector<int> column_begin(static_cast<std::size_t>(width) * (r.j1 - r.j0) + 1, 0);
  std::vector<std::pair<int, int>> ends;  // (node, triangle's local index)
  double length = 0;
  for (int j = r.j0; j < r.j1; ++j)
    for (int i = r.i0; i < r.i1; ++i) {
      column_begin[static_cast<std::size_t>(j - r.j0) * width + (i - r.i0)] =
          static_cast<int>(nodes.size());
      for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) {
        const double lo = std::max(v->lo, r.z0), hi = std::min(v->hi, r.z1);
        if (!(hi > lo)) continue;
        const int n = static_cast<int>(nodes.size());
        nodes.push_back({lo, hi});
        length += hi - lo;
        if (v->lo >= r.z0 && v->lo_triangle >= 0 && local[v->lo_triangle] >= 0)
          ends.emplace_back(n, local[v->lo_triangle]);
        if (v->hi <= r.z1 && v->hi_triangle >= 0 && local[v->hi_triangle] >= 0)
          ends.emplace_back(n, local[v->hi_triangle]);
      }
    }
  column_begin.back() = static_cast<int>(nodes.size());
  for (int k = 0; k < t_count; ++k) local[triangles[k]] = -1;

  CellParts out;
  out.organ_volume = length * grid.spacing() * grid.spacing();
  UnionFind sets(t_count + nodes.size());
  for (const auto& [n, k] : ends) sets.join(t_count + n, k);
  auto column = [&](int i, int j) {
    const std::size_t c = static_cast<std::size_t>(j - r.j0) * width + (i - r.i0);
    return std::make_pair(column_begin[c], column_begin[c + 1]);
  };
  auto join_overlapping = [&](std::pair<int, int> a, std::pair<int, int> b) {
    for (int p = a.first, q = b.first; p < a.second && q < b.second;) {
      if (std::min(nodes[p].hi, nodes[q].hi) > std::max(nodes[p].lo, nodes[q].lo))
        sets.join(t_count + p, t_count + q);
      nodes[p].hi < nodes[q].hi ? ++p : ++q;
    }
  };
  for (int j = r.j0; j < r.j1; ++j)
    for (int i = r.i0; i < r.i1; ++i) {
      if (i > r.i0) join_overlapping(column(i, j), column(i - 1, j));
      if (j > r.j0) join_overlapping(column(i, j), column(i, j - 1));
    }
  // Clipped triangles sharing a mesh edge.
  std::unordered_map<std::uint64_t, int> edge_owner;
  edge_owner.reserve(3 * triangles.size());
  for (int k = 0; k < t_count; ++k) {
    if (begin[k + 1] == begin[k]) continue;
    const auto& tri = mesh.triangles[triangles[k]];
    for (int e = 0; e < 3; ++e) {
      const auto a = static_cast<std::uint32_t>(std::min(tri[e], tri[(e + 1) % 3]));
      const auto b = static_cast<std::uint32_t>(std::max(tri[e], tri[(e + 1) % 3]));
      const auto [it, inserted] = edge_owner.emplace((std::uint64_t{a} << 32) | b, k);
      if (!inserted) sets.join(it->second, k);
    }
  }

  // Cell corners inside the organ join the interval that ends on them, on
  // the line half a column in from the corner.
  bool ambiguous = false;
  std::vector<std::pair<int, Vec3>> corners;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p(c & 1 ? box.max.x() : box.min.x(), c & 2 ? box.max.y() : box.min.y(),
                 c & 4 ? box.max.z() : box.min.z());
    if (!grid.contains(p)) continue;
    const auto [first, last] = column(c & 1 ? r.i1 - 1 : r.i0, c & 2 ? r.j1 - 1 : r.j0);
    int owner = -1;
    for (int n = first; n < last; ++n)
      if ((c & 4) ? nodes[n].hi == r.z1 : nodes[n].lo == r.z0) owner = t_count + n;
    if (owner < 0) ambiguous = true;
    corners.emplace_back(owner, p);
  }

  // One point set a piece; pieces of surface that no line meets (slivers
  // thinner than a column) go to the piece nearest to them.
  std::unordered_map<int, std::size_t> piece_of_root;
  std::vector<std::vector<Vec3>> pieces;
  std::vector<bool> has_volume;
  auto piece = [&](int id) -> std::size_t {
    const int root = sets.find(id);
    const auto [it, inserted] = piece_of_root.emplace(root, pieces.size());
    if (inserted) pieces.emplace_back(), has_volume.push_back(false);
    return it->second;
  };
  for (std::size_t n = 0; n < nodes.size(); ++n)
    has_volume[piece(t_count + static_cast<int>(n))] = true;
  for (int k = 0; k < t_count; ++k)
    if (begin[k + 1] > begin[k]) {
      auto& target = pieces[piece(k)];
      target.insert(target.end(), points.begin() + begin[k], points.begin() + begin[k + 1]);
    }
  for (const auto& [owner, p] : corners)
    if (owner >= 0) pieces[piece(owner)].push_back(p);

  std::vector<std::vector<Vec3>> solid;
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (has_volume[k] && !pieces[k].empty()) solid.push_back(std::move(pieces[k]));
  if (ambiguous || solid.empty()) {
    // One hull of everything: covers the cell's organ whatever its pieces.
    solid.assign(1, points);
    for (const auto& corner : corners) solid[0].push_back(corner.second);
  } else {
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (has_volume[k] || pieces[k].empty()) continue;
      const Vec3& p = pieces[k].front();
      std::size_t nearest = 0;
      double best = INFINITY;
      for (std::size_t s = 0; s < solid.size(); ++s)
        for (const Vec3& q : solid[s])
          if ((q - p).squaredNorm() < best) best = (q - p).squaredNorm(), nearest = s;
      solid[nearest].insert(solid[nearest].end(), pieces[k].begin(), pieces[k].end());
    }
  }

  for (auto& set : solid) {
    auto hull = part_hull(deduplicated(std::move(set)));
    if (!hull) {
      if (solid.size() == 1) break;
      // A piece that spans no volume cannot be told apart: one hull for all.
      std::vector<Vec3> all = points;
      for (const auto& corner : corners) all.push_back(corner.second);
      out.hulls.clear();
      if (auto whole = part_hull(deduplicated(std::move(all))))
        out.hulls.push_back(std::move(*whole));
      break;
    }
    out.hulls.push_back(std::move(*hull));
  }
  out.degenerate = out.hulls.empty() && out.organ_volume > 0;
  return out;
}

}  // namespace mirsplan::decomposition

#include "decomposition/hull_columns.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace mirsplan::decomposition {
namespace {

// The columns whose lines pass through the hull's x, y bounds, inclusive.
struct Columns {
  int i0, i1, j0, j1;
};

Columns columns_under(const ColumnGrid& grid, const PartHull& hull) {
  Box box = Box::empty();
  for (const Vec3& v : hull.vertices) box.extend(v);
  const double h = grid.spacing();
  return {std::max(0, static_cast<int>(std::ceil((box.min.x() - grid.x_edge(0)) / h - 0.5))),
          std::min(grid.nx() - 1, static_cast<int>(std::floor((box.max.x() - grid.x_edge(0)) / h - 0.5))),
          std::max(0, static_cast<int>(std::ceil((box.min.y() - grid.y_edge(0)) / h - 0.5))),
          std::min(grid.ny() - 1, static_cast<int>(std::floor((box.max.y() - grid.y_edge(0)) / h - 0.5)))};
}

}  // namespace

Interval hull_interval(const PartHull& hull, double x, double y) {
  Interval v{-INFINITY, INFINITY};
  for (const Eigen::Vector4d& p : hull.planes) {
    const double rest = p[3] - p[0] * x - p[1] * y;
    if (p[2] > 0)
      v.hi = std::min(v.hi, rest / p[2]);
    else if (p[2] < 0)
      v.lo = std::max(v.lo, rest / p[2]);
    else if (rest < 0)
      return {1, 0};
  }
  return v;
}

void add_union(const ColumnGrid& grid, int i, int j, const std::vector<Interval>& on_line,
               LineMeasure& m) {
  double lo = 0, hi = -INFINITY;
  auto flush = [&] {
    if (!(hi > lo)) return;
    double inside = 0;
    for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v)
      inside += std::max(0.0, std::min(v->hi, hi) - std::max(v->lo, lo));
    m.covered += inside;
    m.outside += (hi - lo) - inside;
  };
  for (const Interval& h : on_line) {
    if (h.lo > hi) {
      flush();
      lo = h.lo, hi = h.hi;
    } else {
      hi = std::max(hi, h.hi);
    }
  }
  flush();
}

HullVolumes hull_volumes(const ColumnGrid& grid, const PartHull& hull) {
  const Columns c = columns_under(grid, hull);
  LineMeasure m;
  std::vector<Interval> on_line(1);
  for (int j = c.j0; j <= c.j1; ++j)
    for (int i = c.i0; i <= c.i1; ++i) {
      on_line[0] = hull_interval(hull, grid.x_centre(i), grid.y_centre(j));
      if (on_line[0].hi > on_line[0].lo) add_union(grid, i, j, on_line, m);
    }
  const double area = grid.spacing() * grid.spacing();
  return {m.covered * area, m.outside * area};
}

UnionMeasure measure_union(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls) {
  // Every hull's interval on every line under it, grouped by line.
  std::vector<std::pair<std::size_t, Interval>> pieces;
  for (const PartHull* hull : hulls) {
    const Columns c = columns_under(grid, *hull);
    for (int j = c.j0; j <= c.j1; ++j)
      for (int i = c.i0; i <= c.i1; ++i) {
        const Interval v = hull_interval(*hull, grid.x_centre(i), grid.y_centre(j));
        if (v.hi > v.lo) pieces.emplace_back(static_cast<std::size_t>(j) * grid.nx() + i, v);
      }
  }
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.lo < b.second.lo;
  });
  LineMeasure m;
  std::vector<Interval> on_line;
  for (std::size_t k = 0; k < pieces.size();) {
    const std::size_t column = pieces[k].first;
    on_line.clear();
    for (; k < pieces.size() && pieces[k].first == column; ++k) on_line.push_back(pieces[k].second);
    add_union(grid, static_cast<int>(column % grid.nx()), static_cast<int>(column / grid.nx()),
              on_line, m);
  }
  UnionMeasure out;
  out.organ_volume = grid.volume();
  const double organ = out.organ_volume / (grid.spacing() * grid.spacing());
  out.excess = organ > 0 ? m.outside / organ : 0;
  out.coverage = organ > 0 ? m.covered / organ : 0;
  return out;
}

}  // namespace mirsplan::decomposition

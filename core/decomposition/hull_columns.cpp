#include "decomposition/hull_columns.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>

namespace mirsplan::decomposition {
namespace {

// The columns whose lines pass through the hull's x, y bounds.
ColumnGrid::Columns columns_under(const ColumnGrid& grid, const PartHull& hull) {
  Box box = Box::empty();
  for (const Vec3& v : hull.vertices) box.extend(v);
  return grid.columns_within(box.min.x(), box.max.x(), box.min.y(), box.max.y());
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
  const ColumnGrid::Columns c = columns_under(grid, hull);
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

// Calls visit(i, j, on_line) for every line some hull crosses, with the
// hulls' intervals on it sorted by lo.
template <typename Visit>
void for_each_line(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls, Visit visit) {
  std::vector<std::pair<std::size_t, Interval>> pieces;
  for (const PartHull* hull : hulls) {
    const ColumnGrid::Columns c = columns_under(grid, *hull);
    for (int j = c.j0; j <= c.j1; ++j)
      for (int i = c.i0; i <= c.i1; ++i) {
        const Interval v = hull_interval(*hull, grid.x_centre(i), grid.y_centre(j));
        if (v.hi > v.lo) pieces.emplace_back(static_cast<std::size_t>(j) * grid.nx() + i, v);
      }
  }
  std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.lo < b.second.lo;
  });
  std::vector<Interval> on_line;
  for (std::size_t k = 0; k < pieces.size();) {
    const std::size_t column = pieces[k].first;
    on_line.clear();
    for (; k < pieces.size() && pieces[k].first == column; ++k) on_line.push_back(pieces[k].second);
    visit(static_cast<int>(column % grid.nx()), static_cast<int>(column / grid.nx()), on_line);
  }
}

UnionMeasure measure_union(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls) {
  LineMeasure m;
  for_each_line(grid, hulls, [&](int i, int j, const std::vector<Interval>& on_line) {
    add_union(grid, i, j, on_line, m);
  });
  UnionMeasure out;
  out.organ_volume = grid.volume();
  const double organ = out.organ_volume / (grid.spacing() * grid.spacing());
  out.excess = organ > 0 ? m.outside / organ : 0;
  out.coverage = organ > 0 ? m.covered / organ : 0;
  return out;
}

void uncovered(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls,
               const std::function<void(const Vec3&, const Vec3&)>& visit) {
  std::vector<char> crossed(static_cast<std::size_t>(grid.nx()) * grid.ny(), 0);
  for_each_line(grid, hulls, [&](int i, int j, const std::vector<Interval>& on_line) {
    crossed[static_cast<std::size_t>(j) * grid.nx() + i] = 1;
    const double x = grid.x_centre(i), y = grid.y_centre(j);
    for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) {
      double from = v->lo;  // what of [lo, hi] no hull holds, bottom up
      for (const Interval& h : on_line) {
        if (h.lo > from && h.lo < v->hi) visit(Vec3(x, y, from), Vec3(x, y, h.lo));
        if (h.hi > from) from = h.hi;
        if (from >= v->hi) break;
      }
      if (from < v->hi) visit(Vec3(x, y, from), Vec3(x, y, v->hi));
    }
  });
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      if (!crossed[static_cast<std::size_t>(j) * grid.nx() + i])
        for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v)
          visit(Vec3(grid.x_centre(i), grid.y_centre(j), v->lo),
                Vec3(grid.x_centre(i), grid.y_centre(j), v->hi));
}

}  // namespace mirsplan::decomposition

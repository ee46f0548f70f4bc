#include "decomposition/column_grid.h"

#include <algorithm>
#include <cmath>

namespace mirsplan::decomposition {
namespace {

constexpr int kBin = 4;

double orient(const Vec3& p, const Vec3& q, double x, double y) {
  return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
}

// The bin of an offset from the grid's origin along x or y, clamped to the grid.
int bin_of(double offset, double h, int bins) {
  return std::clamp(static_cast<int>(std::floor(offset / h)) / kBin, 0, bins - 1);
}

}  // namespace

struct ColumnGrid::Crossing {
  std::size_t column;
  double z;
  int weight;
  int triangle;
  bool operator<(const Crossing& o) const {
    return column != o.column ? column < o.column : z < o.z;
  }
};

bool ColumnGrid::crossing(int t, double x, double y, double& z) const {
  const auto& tri = mesh_.triangles[t];
  const int s = weight_[t] < 0 ? 1 : -1;  // sign of the projected area
  double e[3];
  for (int k = 0; k < 3; ++k) {
    const int u = tri[k], v = tri[(k + 1) % 3];
    const int p = std::min(u, v), q = std::max(u, v);
    // Computed from the canonical order, so both triangles on an edge get the
    // same number and opposite sides: exactly one of them claims a tie.
    const double value = orient(mesh_.vertices[p], mesh_.vertices[q], x, y);
    const int sigma = u == p ? s : -s;
    if (!(sigma * value > 0 || (value == 0 && sigma > 0))) return false;
    e[k] = u == p ? value : -value;  // orient(u, v, point)
  }
  const Vec3& a = mesh_.vertices[tri[0]];
  const Vec3& b = mesh_.vertices[tri[1]];
  const Vec3& c = mesh_.vertices[tri[2]];
  const double area = e[0] + e[1] + e[2];
  // Barycentric weights: edge (b,c) weighs a, (c,a) weighs b, (a,b) weighs c.
  z = (e[1] * a.z() + e[2] * b.z() + e[0] * c.z()) / area;
  return true;
}

ColumnGrid::ColumnGrid(const TriangleMesh& mesh, double spacing) : mesh_(mesh), h_(spacing) {
  const Box box = bounds(mesh);
  x0_ = box.min.x() - 0.25 * h_;
  y0_ = box.min.y() - 0.25 * h_;
  nx_ = static_cast<int>(std::floor((box.max.x() - x0_) / h_)) + 1;
  ny_ = static_cast<int>(std::floor((box.max.y() - y0_) / h_)) + 1;

  weight_.assign(mesh.triangles.size(), 0);
  std::vector<Crossing> crossings;
  bins_x_ = (nx_ + kBin - 1) / kBin;
  bins_y_ = (ny_ + kBin - 1) / kBin;
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(bins_x_) * bins_y_);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    add_triangle(static_cast<int>(t), crossings, bins);
  bin_offsets_.assign(1, 0);
  for (const auto& bin : bins) {
    bin_triangles_.insert(bin_triangles_.end(), bin.begin(), bin.end());
    bin_offsets_.push_back(bin_triangles_.size());
  }

  // Line by line, bottom to top.
  std::sort(crossings.begin(), crossings.end());
  offsets_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  std::size_t k = 0;
  for (std::size_t column = 0; column + 1 < offsets_.size(); ++column) {
    offsets_[column] = intervals_.size();
    const std::size_t first = k;
    while (k < crossings.size() && crossings[k].column == column) ++k;
    if (k == first) continue;
    ++lines_;
    add_intervals(crossings.data() + first, crossings.data() + k);
  }
  offsets_.back() = intervals_.size();
}

void ColumnGrid::add_triangle(int t, std::vector<Crossing>& crossings,
                              std::vector<std::vector<int>>& bins) {
  const auto& tri = mesh_.triangles[t];
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) return;
  const Vec3& a = mesh_.vertices[tri[0]];
  const Vec3& b = mesh_.vertices[tri[1]];
  const Vec3& c = mesh_.vertices[tri[2]];
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (area == 0) return;  // vertical: parallel to the lines
  // Outward normal pointing down: a line going up enters here.
  weight_[t] = area < 0 ? 1 : -1;
  const double lo_x = std::min({a.x(), b.x(), c.x()}), hi_x = std::max({a.x(), b.x(), c.x()});
  const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
  // The lines through its projection's bounds: those whose centres lie within.
  const Columns lines = columns_within(lo_x, hi_x, lo_y, hi_y);
  for (int j = lines.j0; j <= lines.j1; ++j)
    for (int i = lines.i0; i <= lines.i1; ++i) {
      double z;
      if (crossing(t, x_centre(i), y_centre(j), z))
        crossings.push_back({index(i, j), z, weight_[t], t});
    }
  // The bins its projection's bounds overlap, for contains().
  const int bx0 = bin_of(lo_x - x0_, h_, bins_x_), bx1 = bin_of(hi_x - x0_, h_, bins_x_);
  const int by0 = bin_of(lo_y - y0_, h_, bins_y_), by1 = bin_of(hi_y - y0_, h_, bins_y_);
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      bins[static_cast<std::size_t>(by) * bins_x_ + bx].push_back(t);
}

void ColumnGrid::add_intervals(const Crossing* first, const Crossing* last) {
  int winding = 0;
  for (const Crossing* m = first; m != last; ++m) winding += m->weight;
  if (winding == 0) {  // closed here: inside where the winding number is positive
    int w = 0;
    const Crossing* start = first;
    for (const Crossing* m = first; m != last; ++m) {
      const int before = w;
      w += m->weight;
      if (before <= 0 && w > 0) start = m;
      if (before > 0 && w <= 0 && m->z > start->z)
        intervals_.push_back({start->z, m->z, start->triangle, m->triangle});
    }
  } else {  // a hole in the surface: pair the crossings even-odd
    ++open_lines_;
    for (const Crossing* m = first; last - m >= 2; m += 2)
      if ((m + 1)->z > m->z)
        intervals_.push_back({m->z, (m + 1)->z, m->triangle, (m + 1)->triangle});
  }
}

ColumnGrid::Columns ColumnGrid::columns_within(double lo_x, double hi_x, double lo_y,
                                               double hi_y) const {
  return {std::max(0, static_cast<int>(std::ceil((lo_x - x0_) / h_ - 0.5))),
          std::min(nx_ - 1, static_cast<int>(std::floor((hi_x - x0_) / h_ - 0.5))),
          std::max(0, static_cast<int>(std::ceil((lo_y - y0_) / h_ - 0.5))),
          std::min(ny_ - 1, static_cast<int>(std::floor((hi_y - y0_) / h_ - 0.5)))};
}

bool ColumnGrid::contains(const Vec3& p) const {
  const int bx = static_cast<int>(std::floor((p.x() - x0_) / h_)) / kBin;
  const int by = static_cast<int>(std::floor((p.y() - y0_) / h_)) / kBin;
  if (p.x() < x0_ || p.y() < y0_ || bx >= bins_x_ || by >= bins_y_) return false;
  const std::size_t bin = static_cast<std::size_t>(by) * bins_x_ + bx;
  int winding = 0;
  for (std::size_t m = bin_offsets_[bin]; m < bin_offsets_[bin + 1]; ++m) {
    const int t = bin_triangles_[m];
    double z;
    if (weight_[t] != 0 && crossing(t, p.x(), p.y(), z) && z > p.z()) winding -= weight_[t];
  }
  return winding > 0;
}

void ColumnGrid::fill_gaps(const std::vector<char>& inner) {
  std::vector<Interval> joined;
  std::vector<std::size_t> offsets(offsets_.size(), 0);
  for (std::size_t column = 0; column + 1 < offsets_.size(); ++column) {
    offsets[column] = joined.size();
    for (std::size_t k = offsets_[column]; k < offsets_[column + 1]; ++k) {
      const Interval& v = intervals_[k];
      if (k > offsets_[column] && inner[joined.back().hi_triangle] && inner[v.lo_triangle]) {
        joined.back().hi = v.hi;
        joined.back().hi_triangle = v.hi_triangle;
      } else {
        joined.push_back(v);
      }
    }
  }
  offsets.back() = joined.size();
  intervals_ = std::move(joined);
  offsets_ = std::move(offsets);
}

double ColumnGrid::volume() const {
  double length = 0;
  for (const Interval& v : intervals_) length += v.hi - v.lo;
  return length * h_ * h_;
}

}  // namespace mirsplan::decomposition

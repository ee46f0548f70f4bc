// The organ measured on vertical lines (columns) through a regular grid in x
// and y: each line is cut exactly with the surface, giving the intervals of z
// that lie inside. The same crossing rule answers point-in-organ queries.
// Shared edges and vertices are claimed by exactly one triangle (a
// tie-breaking rule on canonically ordered edges), so a line through a mesh
// edge is not counted twice; inside is where the winding number is positive.
#pragma once

#include <cstddef>
#include <vector>

#include <mirsplan/mesh.h>

namespace mirsplan::decomposition {

struct Interval {
  double lo;
  double hi;
  int lo_triangle = -1;  // the triangles the line crosses at lo and at hi
  int hi_triangle = -1;
};

class ColumnGrid {
 public:
  // `mesh` must face outward (signed_volume > 0).
  ColumnGrid(const TriangleMesh& mesh, double spacing);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double spacing() const { return h_; }
  double x_edge(int i) const { return x0_ + i * h_; }  // left edge of column i
  double y_edge(int j) const { return y0_ + j * h_; }
  double x_centre(int i) const { return x0_ + (i + 0.5) * h_; }
  double y_centre(int j) const { return y0_ + (j + 0.5) * h_; }

  // The organ's z-intervals on column (i, j), sorted and disjoint.
  const Interval* begin(int i, int j) const { return &intervals_[offsets_[index(i, j)]]; }
  const Interval* end(int i, int j) const { return &intervals_[offsets_[index(i, j) + 1]]; }

  bool contains(const Vec3& p) const;

  // The columns whose lines pass within [lo_x, hi_x] x [lo_y, hi_y]: i in
  // [i0, i1], j in [j0, j1] (empty when i0 > i1 or j0 > j1).
  struct Columns {
    int i0, i1, j0, j1;
  };
  Columns columns_within(double lo_x, double hi_x, double lo_y, double hi_y) const;

  // Joins consecutive intervals on each line where the gap between them
  // opens and closes on triangles that `inner` marks (one entry a triangle):
  // the lumen inside a hollow tube's inner wall becomes part of the organ.
  void fill_gaps(const std::vector<char>& inner);

  std::size_t lines() const { return lines_; }            // columns with any interval
  std::size_t open_lines() const { return open_lines_; }  // unbalanced crossings
  double volume() const;                                  // sum of lengths x spacing²

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
  // Whether triangle t covers (x, y) under the tie rule; if so its z there.
  bool crossing(int t, double x, double y, double& z) const;
  // Where a line crosses the surface (column_grid.cpp).
  struct Crossing;
  // The constructor's stages: triangle t's weight, its crossings with the
  // lines and its bins; then one line's intervals from its crossings sorted
  // in z, [first, last).
  void add_triangle(int t, std::vector<Crossing>& crossings, std::vector<std::vector<int>>& bins);
  void add_intervals(const Crossing* first, const Crossing* last);

  const TriangleMesh& mesh_;
  std::vector<int> weight_;  // per triangle: +1 entering going up, -1 leaving, 0 vertical
  double x0_ = 0, y0_ = 0, h_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::size_t> offsets_;
  std::vector<Interval> intervals_;
  std::size_t lines_ = 0, open_lines_ = 0;
  // Triangles by the bins (kBin x kBin columns) their projections overlap.
  int bins_x_ = 0, bins_y_ = 0;
  std::vector<std::size_t> bin_offsets_;
  std::vector<int> bin_triangles_;
};

}  // namespace mirsplan::decomposition

#include <algorithm>
#include <cmath>
#include <numeric>

#include <mirsplan/decomposition.h>

#include "decomposition/cell_points.h"
#include "decomposition/column_grid.h"
#include "decomposition/part_hull.h"

namespace mirsplan {
namespace {

using decomposition::ColumnGrid;
using decomposition::Interval;
using decomposition::PartHull;

// Cut positions tried per axis, as fractions of the content's extent.
constexpr int kCutsPerAxis = 8;
// How many of the best-ranked cuts are tried before a cell is left whole.
constexpr int kCutAttempts = 3;

// A cell: columns [i0, i1) x [j0, j1) and z in [z0, z1].
struct Cell {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  double z0 = 0, z1 = 0;
  std::vector<int> triangles;
  double organ_volume = 0;  // measured on the columns
  PartHull hull;
  bool whole = false;  // no cut improves it
  double excess() const { return hull.volume - organ_volume; }
};

// The part of column (i, j)'s intervals within [z0, z1].
template <typename Visit>
void clipped(const ColumnGrid& grid, int i, int j, double z0, double z1, Visit visit) {
  for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) {
    const double lo = std::max(v->lo, z0), hi = std::min(v->hi, z1);
    if (hi > lo) visit(lo, hi);
  }
}

Box cell_box(const ColumnGrid& grid, const Cell& c) {
  Box box;
  box.min = Vec3(grid.x_edge(c.i0), grid.y_edge(c.j0), c.z0);
  box.max = Vec3(grid.x_edge(c.i1), grid.y_edge(c.j1), c.z1);
  return box;
}

double organ_volume(const ColumnGrid& grid, const Cell& c) {
  double length = 0;
  for (int j = c.j0; j < c.j1; ++j)
    for (int i = c.i0; i < c.i1; ++i)
      clipped(grid, i, j, c.z0, c.z1, [&](double lo, double hi) { length += hi - lo; });
  return length * grid.spacing() * grid.spacing();
}

// The lowest and highest organ point of each sampled column: an inner
// approximation of the cell's hull, cheap enough to rank many cuts.
std::vector<Vec3> sample_points(const ColumnGrid& grid, const Cell& c, int stride) {
  std::vector<Vec3> points;
  for (int j = c.j0; j < c.j1; ++j) {
    if (j % stride) continue;
    for (int i = c.i0; i < c.i1; ++i) {
      if (i % stride) continue;
      double lo = INFINITY, hi = -INFINITY;
      clipped(grid, i, j, c.z0, c.z1, [&](double a, double b) {
        lo = std::min(lo, a);
        hi = std::max(hi, b);
      });
      if (hi < lo) continue;
      points.emplace_back(grid.x_centre(i), grid.y_centre(j), lo);
      points.emplace_back(grid.x_centre(i), grid.y_centre(j), hi);
    }
  }
  return points;
}

struct Content {
  int i_min = INT32_MAX, i_max = -1, j_min = INT32_MAX, j_max = -1;
  double z_min = INFINITY, z_max = -INFINITY;
  int columns = 0;
};

Content content_of(const ColumnGrid& grid, const Cell& c) {
  Content k;
  for (int j = c.j0; j < c.j1; ++j)
    for (int i = c.i0; i < c.i1; ++i) {
      bool any = false;
      clipped(grid, i, j, c.z0, c.z1, [&](double lo, double hi) {
        any = true;
        k.z_min = std::min(k.z_min, lo);
        k.z_max = std::max(k.z_max, hi);
      });
      if (!any) continue;
      ++k.columns;
      k.i_min = std::min(k.i_min, i), k.i_max = std::max(k.i_max, i);
      k.j_min = std::min(k.j_min, j), k.j_max = std::max(k.j_max, j);
    }
  return k;
}

struct Cut {
  Cell low, high;
  double score = 0;
};

// Both halves of `c` cut along `axis` at column edge `k` (x, y) or at `z`.
Cut make_cut(const Cell& c, int axis, int k, double z) {
  Cut cut;
  cut.low = cut.high = Cell{c.i0, c.i1, c.j0, c.j1, c.z0, c.z1, {}, 0, {}, false};
  if (axis == 0) cut.low.i1 = cut.high.i0 = k;
  if (axis == 1) cut.low.j1 = cut.high.j0 = k;
  if (axis == 2) cut.low.z1 = cut.high.z0 = z;
  return cut;
}

std::vector<Cut> ranked_cuts(const ColumnGrid& grid, const Cell& c, int surface_points) {
  const Content k = content_of(grid, c);
  std::vector<Cut> cuts;
  if (k.columns == 0) return cuts;
  const int stride =
      std::max(1, static_cast<int>(std::lround(std::sqrt(2.0 * k.columns / surface_points))));
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<int> columns;
    for (int f = 1; f < kCutsPerAxis; ++f) {
      const double fraction = static_cast<double>(f) / kCutsPerAxis;
      Cut cut;
      if (axis == 2) {
        if (!(k.z_max - k.z_min > 2 * grid.spacing())) break;
        cut = make_cut(c, 2, 0, k.z_min + fraction * (k.z_max - k.z_min));
      } else {
        const int lo = axis == 0 ? k.i_min : k.j_min, hi = axis == 0 ? k.i_max : k.j_max;
        if (hi - lo < 2) break;
        const int edge = lo + 1 + static_cast<int>(std::lround(fraction * (hi - lo - 1)));
        if (std::find(columns.begin(), columns.end(), edge) != columns.end()) continue;
        columns.push_back(edge);
        cut = make_cut(c, axis, edge, 0);
      }
      cut.score = decomposition::hull_volume(sample_points(grid, cut.low, stride)) +
                  decomposition::hull_volume(sample_points(grid, cut.high, stride));
      cuts.push_back(std::move(cut));
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.score < b.score; });
  return cuts;
}

enum class Made { part, empty, degenerate };

// Fills in the cell's triangles, organ volume and exact hull.
Made make_exact(const TriangleMesh& mesh, const std::vector<Box>& triangle_bounds,
                const ColumnGrid& grid, const std::vector<int>& parent_triangles, Cell& c) {
  const Box box = cell_box(grid, c);
  c.triangles = decomposition::triangles_meeting(parent_triangles, triangle_bounds, box);
  c.organ_volume = organ_volume(grid, c);
  auto hull = decomposition::part_hull(decomposition::cell_points(mesh, c.triangles, box, grid));
  if (hull) {
    c.hull = std::move(*hull);
    return Made::part;
  }
  // A flat piece of surface on the cell's face belongs to the neighbour too.
  return c.organ_volume > 0 ? Made::degenerate : Made::empty;
}

// The hull's z-interval on the vertical line through (x, y); empty if lo > hi.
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

// Excess and coverage on the columns: exact along each line, sampled in x, y.
// Each hull lies in its cell, and the cells do not overlap, so per-cell sums
// are sums over the union.
void measure(const ColumnGrid& grid, const std::vector<Cell>& cells, Decomposition& out) {
  double organ = 0, covered = 0, outside = 0;
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) organ += v->hi - v->lo;
  for (const Cell& c : cells)
    for (int j = c.j0; j < c.j1; ++j)
      for (int i = c.i0; i < c.i1; ++i) {
        const Interval h = hull_interval(c.hull, grid.x_centre(i), grid.y_centre(j));
        if (!(h.hi > h.lo)) continue;
        double inside = 0;
        for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v)
          inside += std::max(0.0, std::min(v->hi, h.hi) - std::max(v->lo, h.lo));
        covered += inside;
        outside += (h.hi - h.lo) - inside;
      }
  const double area = grid.spacing() * grid.spacing();
  out.measured_volume = organ * area;
  out.excess = organ > 0 ? outside / organ : 0;
  out.coverage = organ > 0 ? covered / organ : 0;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                      .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                      .norm();
  return area;
}

}  // namespace

Decomposition decompose(const TriangleMesh& input, const DecompositionOptions& options) {
  if (options.max_parts < 1) throw DecompositionError("max_parts must be at least 1");
  if (options.surface_points < 8) throw DecompositionError("surface_points must be at least 8");
  for (const Vec3& v : input.vertices)
    if (!v.allFinite()) throw DecompositionError("a vertex is not finite");
  for (const auto& t : input.triangles)
    for (int k : t)
      if (k < 0 || static_cast<std::size_t>(k) >= input.vertices.size())
        throw DecompositionError("a triangle refers to a vertex that does not exist");
  TriangleMesh mesh = input;
  double volume = signed_volume(mesh);
  if (volume < 0) flip_orientation(mesh), volume = -volume;
  const Box box = bounds(mesh);
  const Vec3 extent = box.extent();
  if (mesh.triangles.empty() || !(volume > 1e-9 * extent.prod()))
    throw DecompositionError("the surface encloses no volume (it is flat or not closed)");

  Decomposition out;
  out.volume = volume;
  out.resolution = options.resolution > 0
                       ? options.resolution
                       : std::min(extent.maxCoeff() / 300.0, 0.25 * volume / surface_area(mesh));
  const ColumnGrid grid(mesh, out.resolution);
  out.lines = grid.lines();
  out.open_lines = grid.open_lines();
  if (grid.lines() == 0 || grid.open_lines() > 0.05 * grid.lines())
    throw DecompositionError("the surface is not closed: " + std::to_string(grid.open_lines()) +
                             " of " + std::to_string(grid.lines()) +
                             " vertical lines cross it an odd number of times");

  std::vector<Box> triangle_bounds;
  triangle_bounds.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Box b = Box::empty();
    for (int k : t) b.extend(mesh.vertices[k]);
    triangle_bounds.push_back(b);
  }
  std::vector<int> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);

  Cell root{0, grid.nx(), 0, grid.ny(), box.min.z(), box.max.z(), {}, 0, {}, false};
  if (make_exact(mesh, triangle_bounds, grid, all, root) != Made::part)
    throw DecompositionError("the surface encloses no volume (it is flat or not closed)");
  std::vector<Cell> cells{std::move(root)};

  const double target = options.max_excess * grid.volume();
  for (int round = 0; round < 4 * options.max_parts; ++round) {
    double total = 0;
    for (const Cell& c : cells) total += std::max(0.0, c.excess());
    if (total <= target) break;
    if (static_cast<int>(cells.size()) >= options.max_parts) break;
    std::size_t worst = cells.size();
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (!cells[k].whole && (worst == cells.size() || cells[k].excess() > cells[worst].excess()))
        worst = k;
    if (worst == cells.size() || cells[worst].excess() <= 0) break;

    std::vector<Cut> cuts = ranked_cuts(grid, cells[worst], options.surface_points);
    bool done = false;
    for (int attempt = 0; attempt < kCutAttempts && attempt < static_cast<int>(cuts.size());
         ++attempt) {
      Cut& cut = cuts[attempt];
      const Made low = make_exact(mesh, triangle_bounds, grid, cells[worst].triangles, cut.low);
      const Made high = make_exact(mesh, triangle_bounds, grid, cells[worst].triangles, cut.high);
      if (low == Made::degenerate || high == Made::degenerate) continue;
      if (low == Made::empty && high == Made::empty) continue;
      const double before = cells[worst].excess();
      const double after =
          (low == Made::part ? cut.low.excess() : 0) + (high == Made::part ? cut.high.excess() : 0);
      if (!(after < before)) continue;
      std::vector<Cell> halves;
      if (low == Made::part) halves.push_back(std::move(cut.low));
      if (high == Made::part) halves.push_back(std::move(cut.high));
      cells[worst] = std::move(halves[0]);
      if (halves.size() > 1) cells.push_back(std::move(halves[1]));
      done = true;
      break;
    }
    if (!done) cells[worst].whole = true;
  }

  measure(grid, cells, out);
  for (Cell& c : cells) {
    out.hull_vertices += c.hull.vertices.size();
    out.parts.push_back(PartSpec{std::move(c.hull.vertices)});
  }
  return out;
}

}  // namespace mirsplan

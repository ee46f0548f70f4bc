#include <algorithm>
#include <cmath>
#include <numeric>

#include <mirsplan/decomposition.h>

#include "decomposition/cell_parts.h"
#include "decomposition/cell_points.h"
#include "decomposition/column_grid.h"
#include "decomposition/decompose_tube.h"
#include "decomposition/hull_columns.h"
#include "decomposition/part_hull.h"

namespace mirsplan {
namespace {

using decomposition::ColumnGrid;
using decomposition::hull_interval;
using decomposition::Interval;
using decomposition::PartHull;

// Cut positions tried per axis, as fractions of the content's extent.
constexpr int kCutsPerAxis = 8;
// How many of the best-ranked cuts are tried before a cell is left whole.
constexpr int kCutAttempts = 3;

// A cell and the parts of the organ inside it.
struct Cell {
  decomposition::CellRange range;
  std::vector<int> triangles;
  decomposition::CellParts parts;
  double hull_volume = 0;
  bool whole = false;  // no cut improves it
  double excess() const { return hull_volume - parts.organ_volume; }
};

// The part of column (i, j)'s intervals within [z0, z1].
template <typename Visit>
void clipped(const ColumnGrid& grid, int i, int j, double z0, double z1, Visit visit) {
  for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) {
    const double lo = std::max(v->lo, z0), hi = std::min(v->hi, z1);
    if (hi > lo) visit(lo, hi);
  }
}

// The lowest and highest organ point of each sampled column: an inner
// approximation of the cell's hull, cheap enough to rank many cuts.
std::vector<Vec3> sample_points(const ColumnGrid& grid, const decomposition::CellRange& c,
                                int stride) {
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

Content content_of(const ColumnGrid& grid, const decomposition::CellRange& c) {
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
Cut make_cut(const decomposition::CellRange& c, int axis, int k, double z) {
  Cut cut;
  cut.low.range = cut.high.range = c;
  if (axis == 0) cut.low.range.i1 = cut.high.range.i0 = k;
  if (axis == 1) cut.low.range.j1 = cut.high.range.j0 = k;
  if (axis == 2) cut.low.range.z1 = cut.high.range.z0 = z;
  return cut;
}

std::vector<Cut> ranked_cuts(const ColumnGrid& grid, const decomposition::CellRange& c,
                             int surface_points) {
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
      cut.score = decomposition::hull_volume(sample_points(grid, cut.low.range, stride)) +
                  decomposition::hull_volume(sample_points(grid, cut.high.range, stride));
      cuts.push_back(std::move(cut));
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.score < b.score; });
  return cuts;
}

// What the decomposition shares while it cuts.
struct Work {
  const TriangleMesh& mesh;
  const ColumnGrid& grid;
  std::vector<Box> triangle_bounds;
  std::vector<int> local;  // scratch for cell_parts
};

// Fills in the cell's triangles and parts; false when its organ spans no volume.
bool make_exact(Work& w, const std::vector<int>& parent_triangles, Cell& c) {
  c.triangles = decomposition::triangles_meeting(parent_triangles, w.triangle_bounds,
                                                 decomposition::cell_box(w.grid, c.range));
  c.parts = decomposition::cell_parts(w.mesh, c.triangles, w.grid, c.range, w.local);
  c.hull_volume = 0;
  for (const PartHull& h : c.parts.hulls) c.hull_volume += h.volume;
  return !c.parts.degenerate;
}

std::size_t part_count(const std::vector<Cell>& cells) {
  std::size_t n = 0;
  for (const Cell& c : cells) n += c.parts.hulls.size();
  return n;
}

// Excess and coverage on the columns: exact along each line, sampled in x, y.
// A cell's hulls lie in the cell and cells do not overlap, so the union of
// all hulls on a line is the union, cell by cell, of that cell's hulls.
void measure(const ColumnGrid& grid, const std::vector<Cell>& cells, Decomposition& out) {
  double organ = 0;
  decomposition::LineMeasure m;
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      for (const Interval* v = grid.begin(i, j); v != grid.end(i, j); ++v) organ += v->hi - v->lo;
  std::vector<Interval> on_line;
  for (const Cell& c : cells)
    for (int j = c.range.j0; j < c.range.j1; ++j)
      for (int i = c.range.i0; i < c.range.i1; ++i) {
        on_line.clear();
        for (const PartHull& hull : c.parts.hulls) {
          const Interval h = hull_interval(hull, grid.x_centre(i), grid.y_centre(j));
          if (h.hi > h.lo) on_line.push_back(h);
        }
        std::sort(on_line.begin(), on_line.end(),
                  [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
        decomposition::add_union(grid, i, j, on_line, m);
      }
  const double area = grid.spacing() * grid.spacing();
  out.measured_volume = organ * area;
  out.excess = organ > 0 ? m.outside / organ : 0;
  out.coverage = organ > 0 ? m.covered / organ : 0;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                      .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                      .norm();
  return area;
}

// A finite, outward-facing copy of the input with a volume; throws otherwise.
TriangleMesh checked_outward(const TriangleMesh& input, double& volume) {
  for (const Vec3& v : input.vertices)
    if (!v.allFinite()) throw DecompositionError("a vertex is not finite");
  for (const auto& t : input.triangles)
    for (int k : t)
      if (k < 0 || static_cast<std::size_t>(k) >= input.vertices.size())
        throw DecompositionError("a triangle refers to a vertex that does not exist");
  TriangleMesh mesh = input;
  volume = signed_volume(mesh);
  if (volume < 0) flip_orientation(mesh), volume = -volume;
  if (mesh.triangles.empty() || !(volume > 1e-9 * bounds(mesh).extent().prod()))
    throw DecompositionError("the surface encloses no volume (it is flat or not closed)");
  return mesh;
}

// The shared state of a decomposition of `mesh` on `grid`.
Work work_for(const TriangleMesh& mesh, const ColumnGrid& grid) {
  Work work{mesh, grid, {}, std::vector<int>(mesh.triangles.size(), -1)};
  work.triangle_bounds.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Box b = Box::empty();
    for (int k : t) b.extend(mesh.vertices[k]);
    work.triangle_bounds.push_back(b);
  }
  return work;
}

// The whole grid as one cell, where the cuts start.
Cell root_cell(Work& work, const Box& box, std::size_t budget) {
  std::vector<int> all(work.mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  Cell root;
  root.range = {0, work.grid.nx(), 0, work.grid.ny(), box.min.z(), box.max.z()};
  if (!make_exact(work, all, root) || root.parts.hulls.empty())
    throw DecompositionError("the surface encloses no volume (it is flat or not closed)");
  if (root.parts.hulls.size() > budget) {
    // More separate pieces than parts allowed: they share one hull.
    std::vector<Vec3> points;
    for (const PartHull& h : root.parts.hulls)
      points.insert(points.end(), h.vertices.begin(), h.vertices.end());
    root.parts.hulls.assign(1, *decomposition::part_hull(points));
    root.hull_volume = root.parts.hulls[0].volume;
  }
  return root;
}

// The cell with the most excess among those a cut may still improve;
// cells.size() when there is none.
std::size_t worst_cell(const std::vector<Cell>& cells) {
  std::size_t worst = cells.size();
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!cells[k].whole && (worst == cells.size() || cells[k].excess() > cells[worst].excess()))
      worst = k;
  return worst;
}

// The best few cuts of cells[worst] by the sampled ranking, built exactly;
// the one that leaves the least excess within the part budget replaces it
// with its halves (the empty ones dropped). None better: the cell is whole.
void cut_worst(Work& work, std::vector<Cell>& cells, std::size_t worst, std::size_t budget,
               int surface_points) {
  std::vector<Cut> cuts = ranked_cuts(work.grid, cells[worst].range, surface_points);
  const std::size_t others = part_count(cells) - cells[worst].parts.hulls.size();
  int best = -1;
  double best_excess = cells[worst].excess();
  for (int k = 0; k < kCutAttempts && k < static_cast<int>(cuts.size()); ++k) {
    Cut& cut = cuts[k];
    if (!make_exact(work, cells[worst].triangles, cut.low) ||
        !make_exact(work, cells[worst].triangles, cut.high))
      continue;
    if (others + cut.low.parts.hulls.size() + cut.high.parts.hulls.size() > budget) continue;
    const double excess = cut.low.excess() + cut.high.excess();
    if (excess < best_excess) best_excess = excess, best = k;
  }
  if (best < 0) {
    cells[worst].whole = true;
    return;
  }
  Cut& cut = cuts[best];
  const bool low = !cut.low.parts.hulls.empty(), high = !cut.high.parts.hulls.empty();
  if (low && high) {
    cells[worst] = std::move(cut.low);
    cells.push_back(std::move(cut.high));
  } else {
    cells[worst] = std::move(low ? cut.low : cut.high);
  }
}

// The cells' hulls as the result's parts.
void collect_parts(std::vector<Cell>& cells, Decomposition& out) {
  for (Cell& c : cells)
    for (PartHull& h : c.parts.hulls) {
      out.hull_vertices += h.vertices.size();
      out.parts.push_back(PartSpec{std::move(h.vertices)});
    }
}

// The solid decomposition: axis-aligned cells, cut where the most empty space is wrapped.
void decompose_cells(const TriangleMesh& mesh, const Box& box, const ColumnGrid& grid,
                     const DecompositionOptions& options, Decomposition& out) {
  Work work = work_for(mesh, grid);
  const int max_parts = part_budget(options, OrganShape::solid);
  const auto budget = static_cast<std::size_t>(max_parts);
  std::vector<Cell> cells;
  cells.push_back(root_cell(work, box, budget));
  // Cut the worst cell until the excess is within target or the parts run out.
  const double target = options.max_excess * grid.volume();
  for (int round = 0; round < 4 * max_parts; ++round) {
    double total = 0;
    for (const Cell& c : cells) total += std::max(0.0, c.excess());
    if (total <= target || part_count(cells) >= budget) break;
    const std::size_t worst = worst_cell(cells);
    if (worst == cells.size() || cells[worst].excess() <= 0) break;
    cut_worst(work, cells, worst, budget, options.surface_points);
  }
  measure(grid, cells, out);
  collect_parts(cells, out);
}

}  // namespace

int part_budget(const DecompositionOptions& options, OrganShape shape) {
  if (options.max_parts > 0) return options.max_parts;
  return shape == OrganShape::tube ? 1024 : 32;
}

double slenderness(const TriangleMesh& mesh) {
  const double volume = std::abs(signed_volume(mesh)), area = surface_area(mesh);
  return volume > 0 ? area * area * area / (36.0 * M_PI * volume * volume) : INFINITY;
}

Decomposition decompose(const TriangleMesh& input, const DecompositionOptions& options) {
  if (options.max_parts < 0) throw DecompositionError("max_parts must be at least 1");
  if (options.surface_points < 8) throw DecompositionError("surface_points must be at least 8");
  if (!(options.segment_length >= 0))
    throw DecompositionError("segment_length must be positive (or 0 for the tube's thickness)");
  Decomposition out;
  const TriangleMesh mesh = checked_outward(input, out.volume);
  const Box box = bounds(mesh);
  const double area = surface_area(mesh);
  out.resolution = options.resolution > 0
                       ? options.resolution
                       : std::min(box.extent().maxCoeff() / 300.0, 0.25 * out.volume / area);
  const ColumnGrid grid(mesh, out.resolution);
  out.lines = grid.lines();
  out.open_lines = grid.open_lines();
  if (grid.lines() == 0 || grid.open_lines() > 0.05 * grid.lines())
    throw DecompositionError("the surface is not closed: " + std::to_string(grid.open_lines()) +
                             " of " + std::to_string(grid.lines()) +
                             " vertical lines cross it an odd number of times");
  if (options.shape == OrganShape::tube)
    decomposition::decompose_tube(mesh, area, grid, options, out);
  else
    decompose_cells(mesh, box, grid, options, out);
  return out;
}

}  // namespace mirsplan

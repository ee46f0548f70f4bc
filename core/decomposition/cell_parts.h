// The convex parts of one cell: the organ inside an axis-aligned cell split
// into its connected pieces, one hull each, so that a cell crossed by two
// loops of bowel wraps each loop rather than the gap between them.
//
// Pieces are joined (union-find) when two clipped triangles share a mesh
// edge, when a measuring line's interval inside the cell starts or ends on a
// triangle, when intervals on neighbouring lines overlap in z, and when a
// cell corner inside the organ lies on an interval's end. Joining too much
// only costs excess; whenever the pieces cannot be told apart safely the cell
// keeps one hull of everything, which covers it by construction.
#pragma once

#include <vector>

#include <mirsplan/mesh.h>

#include "decomposition/column_grid.h"
#include "decomposition/part_hull.h"

namespace mirsplan::decomposition {

// Columns [i0, i1) x [j0, j1) and z in [z0, z1] of a ColumnGrid.
struct CellRange {
  int i0, i1, j0, j1;
  double z0, z1;
};

struct CellParts {
  std::vector<PartHull> hulls;  // empty: no organ in the cell (or only a flat patch of surface)
  double organ_volume = 0;      // measured on the columns
  bool degenerate = false;      // organ inside but no hull spans a volume
};

// `local` has one entry a mesh triangle, all -1; it is used and restored.
CellParts cell_parts(const TriangleMesh& mesh, const std::vector<int>& triangles,
                     const ColumnGrid& grid, const CellRange& range, std::vector<int>& local);

Box cell_box(const ColumnGrid& grid, const CellRange& range);

}  // namespace mirsplan::decomposition

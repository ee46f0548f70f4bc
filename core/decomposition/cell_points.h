// The exact points of (organ ∩ cell) for an axis-aligned cell: the surface's
// triangles clipped to the cell (their corners, and where they cross the
// cell's faces and edges) and the cell's own corners that lie inside the
// organ. Their convex hull contains every point of the organ in the cell: the
// boundary of (organ ∩ cell) is made of clipped triangles and of cross-sections
// on the cell's faces, whose outlines are clipped-triangle edges and cell edges.
#pragma once

#include <vector>

#include <mirsplan/mesh.h>

#include "decomposition/column_grid.h"

namespace mirsplan::decomposition {

// Triangles of `candidates` whose bounding boxes meet `cell`.
std::vector<int> triangles_meeting(const std::vector<int>& candidates,
                                   const std::vector<Box>& triangle_bounds, const Box& cell);

std::vector<Vec3> cell_points(const TriangleMesh& mesh, const std::vector<int>& triangles,
                              const Box& cell, const ColumnGrid& grid);

}  // namespace mirsplan::decomposition

// Clipping the organ's surface to an axis-aligned cell.
#pragma once

#include <vector>

#include <mirsplan/mesh.h>

namespace mirsplan::decomposition {

// Triangles of `candidates` whose bounding boxes meet `cell`.
std::vector<int> triangles_meeting(const std::vector<int>& candidates,
                                   const std::vector<Box>& triangle_bounds, const Box& cell);

// Appends the corners of triangle t clipped to `cell` (none when it misses
// it). A point where an edge crosses a cell face is computed from the edge's
// endpoints in a fixed order, so the two triangles on the edge agree on it.
void clip_triangle(const TriangleMesh& mesh, int t, const Box& cell, std::vector<Vec3>& out);

bool lexicographic_less(const Vec3& a, const Vec3& b);

}  // namespace mirsplan::decomposition

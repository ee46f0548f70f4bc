// The probe's swept volume (docs/model.md, "The probe's swept volume"): the
// region the probe's body covers while its tip follows the path, every pose
// spanning the entry point E to the tip (item 2), as a closed triangle mesh.
#pragma once

#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/mesh.h>
#include <mirsplan/probe.h>

namespace mirsplan {

// The exact signed Euclidean distance from `p` to the pose's body: negative
// inside (minus the depth), zero on the surface. For the prism it is the
// distance to the polygon-extruded body, not the largest plane distance.
double probe_signed_distance(const ProbePose& pose, const Vec3& p);

// Tips along the Bézier path C(u) of `control_points` (all degree+1), from
// start to goal exactly, no two consecutive ones more than `spacing` mm apart
// and hardly more of them than the path's length over `spacing`: picked from
// evenly spaced u, as many as a bound on |C'(u)| needs (at most kMaxSweepTips).
std::vector<Vec3> sweep_tips(const std::vector<Vec3>& control_points, double spacing);
constexpr int kMaxSweepTips = 100000;

// The finest grid cell the sweeps use: a fifth of the probe's radius.
double default_sweep_cell(const ProbeSpec& probe);
// The cell for a mesh of about `max_triangles` at most: marching tetrahedra
// make about 9 triangles a square cell of surface, and the surface is about
// both sides of the fan (entry, tips[i], tips[i+1]) and the longest pose's
// side. Never finer than default_sweep_cell.
double sweep_cell(const ProbeSpec& probe, const Vec3& entry, const std::vector<Vec3>& tips,
                  double max_triangles);

// The union of the probe's poses (entry, tips[i]) as a closed, outward
// oriented mesh (signed_volume() > 0; every edge in exactly two triangles,
// once each way). It is the zero level set of the union's signed distance,
// sampled on a grid of spacing `cell` anchored at `entry` and triangulated
// by marching tetrahedra (6 a cube, along its main diagonal); the same input
// gives the same mesh. Its error is second order in `cell`: about 3 cell^2 /
// (8 radius) across the curved sides, and a corner of ~cell^2 cut off each
// rim and edge (tests/core/geometry/test_swept_volume.cpp derives the tolerance).
// Throws std::invalid_argument for a cell that is not a positive length, or
// one so small that the grid would pass 1 GiB.
TriangleMesh swept_volume(const ProbeSpec& probe, const Vec3& entry, const std::vector<Vec3>& tips,
                          double cell);

// The swept volume of a plan: the tip along the Bézier path of
// `control_points`, tips two cells apart (between two, the probe misses a
// sliver at most (2 cell)^2 / (8 radius) = cell / 10 deep, at the default cell,
// below the grid's own error), the cell from sweep_cell for `max_triangles`.
TriangleMesh path_swept_volume(const ProbeSpec& probe, const Vec3& entry,
                               const std::vector<Vec3>& control_points, double max_triangles);

}  // namespace mirsplan

// One length of tube as a convex part. A node's cell is bounded, toward each
// node near it, by the plane halfway between their centroids (a Voronoi
// cell); nodes share those planes, so their cells do not overlap and leave
// no gap. The part is the hull of the surface clipped to the cell where it
// joins, across mesh edges inside the cell, the surface at the node's own
// voxels: that holds the tube's wall there and its cross-sections on the
// cutting planes, so the hull covers the length of tube between them
// (another loop that crosses the cell is not joined and stays out).
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <mirsplan/mesh.h>

#include "decomposition/part_hull.h"
#include "decomposition/tube_nodes.h"
#include "decomposition/voxel_solid.h"

namespace mirsplan::decomposition {

struct HalfSpace {
  Vec3 normal;
  double offset;  // inside: normal . x <= offset
};

// The mesh's triangles by the voxels their surface passes (each triangle
// sampled every half voxel, a sample going to the nearest inside voxel), and
// the triangles that share an edge with each.
class SurfaceIndex {
 public:
  SurfaceIndex(const TriangleMesh& mesh, const VoxelSolid& solid);

  const TriangleMesh& mesh() const { return mesh_; }
  // Triangles at voxel v: [begin, end).
  const int* at_begin(std::size_t v) const { return &at_[at_offsets_[v]]; }
  const int* at_end(std::size_t v) const { return &at_[at_offsets_[v + 1]]; }
  const int* next_begin(int t) const { return &next_[next_offsets_[t]]; }
  const int* next_end(int t) const { return &next_[next_offsets_[t + 1]]; }
  const Box& bounds(int t) const { return bounds_[static_cast<std::size_t>(t)]; }
  // The voxel nearest triangle t's centroid, behind it; solid.size() if none.
  std::size_t home(int t) const { return home_[static_cast<std::size_t>(t)]; }

 private:
  const TriangleMesh& mesh_;
  std::vector<std::size_t> at_offsets_;
  std::vector<int> at_;
  std::vector<std::size_t> next_offsets_;
  std::vector<int> next_;
  std::vector<Box> bounds_;
  std::vector<std::size_t> home_;
};

// The triangles a part holds and the area (mm²) of each it holds.
using PartSurface = std::vector<std::pair<int, double>>;

// Node k's part, from triangles within `reach` mm of its voxels' box, and
// `extra` points; nullopt when no surface of its own lies in its cell or the
// points span no volume. `held` gets what it holds. `seen` has
// one entry a triangle and is kept between calls (each call uses a fresh
// `epoch`).
std::optional<PartHull> tube_part(const SurfaceIndex& surface, const TubeNodes& nodes, int k,
                                  const std::vector<HalfSpace>& cell, double reach,
                                  const std::vector<Vec3>& extra, PartSurface& held,
                                  std::vector<unsigned>& seen, unsigned epoch);

}  // namespace mirsplan::decomposition

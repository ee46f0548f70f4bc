// Convex hull of a part's surface points, built once when the scene is loaded
// (qhull). Keeps what the penetration queries need: the hull's vertices, its
// vertex adjacency (for hill-climbing support mappings) and its facet planes.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

struct HullFacet {
  Vec3 normal;    // outward unit normal
  double offset;  // normal . x = offset on the facet's plane
  int vertices[3];
};

class ConvexHull {
 public:
  // Throws HullError when the points are fewer than 4, not finite, or span
  // less than three dimensions (all collinear or coplanar).
  static ConvexHull build(const std::vector<Vec3>& points);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<HullFacet>& facets() const { return facets_; }
  // Neighbours of vertex i are neighbours()[offsets()[i] .. offsets()[i+1]).
  const std::vector<int>& neighbour_offsets() const { return neighbour_offsets_; }
  const std::vector<int>& neighbours() const { return neighbours_; }
  double volume() const { return volume_; }
  // Heap bytes the hull holds (its arrays' capacities): what a cache of built
  // scenes counts against its limit.
  std::size_t memory_bytes() const;

  // Index of a vertex maximising d.x. Brute force for small hulls; for large
  // ones, greedy ascent over the vertex graph (exact: on a convex polytope a
  // vertex no neighbour improves on is a global maximum), started from a
  // direction cube map's vertex or from `hint` (any index; -1 for none).
  int support_index(const Vec3& d, int hint = -1) const;
  const Vec3& support(const Vec3& d) const { return vertices_[support_index(d)]; }

 private:
  int climb(const Vec3& d, int start) const;
  int cell_of(const Vec3& d) const;
  void build_direction_cells();

  std::vector<Vec3> vertices_;
  std::vector<HullFacet> facets_;
  std::vector<int> neighbour_offsets_;
  std::vector<int> neighbours_;
  double volume_ = 0.0;
  // Cube map of directions: 6 faces x n x n cells, each with the support
  // vertex of its centre direction, where the climb starts.
  int cells_per_side_ = 0;
  std::vector<int> cell_vertex_;
};

class HullError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mirsplan

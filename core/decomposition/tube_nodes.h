// A tube cut along its length, on its voxels (VoxelSolid). Each connected
// piece of the organ gets the geodesic distance of its voxels from one end
// (Dijkstra over linked voxels from the voxel farthest from an arbitrary one:
// on a tube that lies at an end), and bands of that distance `segment` mm wide
// part it into nodes: one band's connected voxels. Along a tube the bands are
// the tube's cross-sections, so a node is a short length of tube; where two
// branches or two loops meet a band falls into one node per branch. Nodes are
// split further where a part's hull needs it (decompose_tube.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "decomposition/voxel_solid.h"

namespace mirsplan::decomposition {

struct TubeNode {
  std::vector<std::size_t> voxels;  // empty: split and retired
  Vec3 centroid = Vec3::Zero();
  double d_lo = 0, d_hi = 0;  // the geodesic distances (mm) its voxels span
  int piece = 0;              // which connected piece of the organ
};

enum class SplitBy { distance, clusters };

class TubeNodes {
 public:
  TubeNodes(const VoxelSolid& solid, double segment);

  const VoxelSolid& solid() const { return solid_; }
  const std::vector<TubeNode>& nodes() const { return nodes_; }
  int label(std::size_t voxel) const { return label_[voxel]; }
  int pieces() const { return static_cast<int>(ends_.size()); }

  // The nodes linked to node k, ascending.
  std::vector<int> neighbours(int k) const;

  // Splits node k in two halves, by its distances' midpoint or into two
  // clusters of its voxels (two means), each half into its connected pieces
  // (a fragment of a few voxels joins a half it touches); the first piece
  // keeps k, the others are appended.
  // Returns every node the split made (k first); just {k} when the node
  // cannot be split that way.
  std::vector<int> split(int k, SplitBy how);
  // Node k's voxels join node `into`; k is left empty.
  void merge(int k, int into);
  // The node k is most linked to; -1 when it has no neighbour.
  int most_linked(int k) const;
  // Reverts the last split of k, which made `made`.
  void undo_split(const TubeNode& before, const std::vector<int>& made);

  // Every node, each piece from the node at its end and along the tube
  // (depth first, nearer the end first): the order a chain of parts follows.
  std::vector<int> chain_order() const;
  // The centreline's length: the polyline through the nodes' centroids
  // along their links, plus half of each end node's length.
  double centreline_length() const;

 private:
  // The voxels linked to `seed` through voxels that `accept` takes, marked
  // with the current epoch (those already marked are left out).
  template <typename Accept>
  std::vector<std::size_t> component(std::size_t seed, Accept accept);
  // Geodesic distances (mm) over `piece` from `source`; returns the farthest voxel.
  std::size_t geodesic(const std::vector<std::size_t>& piece, std::size_t source);
  void finish(TubeNode& node) const;  // centroid and distance span
  // One entry per link from node k's voxels to another node's: that node.
  std::vector<int> links_out(int k) const;
  // A band's piece of a few voxels (a corner the band's edge cuts off)
  // joins the neighbour it is most linked to.
  void merge_small_nodes();
  // A split's fragments of a few voxels join the half they are most linked to.
  void join_fragments(std::vector<std::vector<std::size_t>>& halves);

  const VoxelSolid& solid_;
  std::vector<int> label_;  // per voxel: its node, -1 outside
  std::vector<float> distance_;
  std::vector<TubeNode> nodes_;
  std::vector<std::size_t> ends_;  // per piece: the voxel at its far end
  std::vector<unsigned> mark_;     // per voxel: the epoch it was last reached in
  unsigned epoch_ = 0;
};

}  // namespace mirsplan::decomposition

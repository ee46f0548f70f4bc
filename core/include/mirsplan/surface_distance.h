// The exact signed distance to a closed triangle surface: an organ as its
// source mesh (or its labelmap's voxel faces) gives it, the truth the
// fidelity report holds the convex model against (docs/fidelity.md).
// An AABB tree over the triangles finds the nearest point; its sign is that
// of the angle-weighted pseudo-normal of the nearest feature (face, edge or
// vertex; Bærentzen and Aanæs, IEEE TVCG 11(3), 2005), exact for a closed,
// consistently oriented surface.
#pragma once

#include <array>
#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/mesh.h>

namespace mirsplan {

class SurfaceDistance {
 public:
  // Oriented either way: an inward mesh (signed_volume < 0) is flipped.
  explicit SurfaceDistance(const TriangleMesh& mesh);

  // Negative inside (minus the depth), zero on the surface.
  double operator()(const Vec3& p) const;
  const Box& bounds() const { return bounds_; }
  std::size_t triangle_count() const { return faces_.size(); }

 private:
  struct Face {
    std::array<int, 3> v;
    Vec3 normal = Vec3::Zero();  // unit, outward
    // Of edge (v[k], v[k+1]): the sum of its faces' normals.
    std::array<Vec3, 3> edge_normal{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  };
  struct Node {
    Box box;
    int first = 0, count = 0;  // a leaf's faces; count 0: an inner node
    int right = 0;             // an inner node's second child (its first is the next node)
  };
  int build(int first, int count);
  // The point of face f nearest p, and the pseudo-normal of its feature.
  Vec3 nearest(const Face& f, const Vec3& p, Vec3& pseudo_normal) const;

  std::vector<Vec3> vertices_;
  std::vector<Vec3> vertex_normal_;  // angle-weighted
  std::vector<Face> faces_;
  std::vector<Node> nodes_;
  Box bounds_;
};

}  // namespace mirsplan

// The expanding polytope of EPA: a closed, convex triangle mesh inside the
// Minkowski difference D, around the origin, with face adjacency. Each
// expansion removes the whole connected region of faces that the new support
// point sees (a depth-first walk from the chosen face, as in van den Bergen's
// EPA) and closes the hole along its horizon, so the mesh stays a manifold
// and convex. libccd 2.1 leaves some visible faces in place, which is why
// its depths are wrong.
//
// Storage is kept across queries (the caller holds one polytope per thread),
// so after the first few queries expand() allocates nothing.
#pragma once

#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

struct EpaFace {
  int v[3];              // counter-clockwise seen from outside
  int adjacent[3];       // face across edge e = (v[e], v[e+1])
  int adjacent_edge[3];  // which edge of that face is the shared one
  Vec3 normal;           // outward unit normal
  double distance;       // normal . v[0]: the origin's distance to the face's plane
};

class EpaPolytope {
 public:
  // Starts from a tetrahedron of D's points (the origin may lie on its
  // boundary). Returns false when the tetrahedron is flat.
  bool reset(const Vec3 tetrahedron[4]);
  // The live face nearest the origin, or -1 when none is left.
  int nearest_face() const;
  const EpaFace& face(int i) const { return faces_[i]; }
  const Vec3& vertex(int i) const { return vertices_[i]; }
  // Adds point w of D beyond face `seen`; false when the mesh would degenerate.
  bool expand(int seen, const Vec3& w);

 private:
  bool make_face(int a, int b, int c);
  void kill(int f) { live_distance_[f] = kDead; }
  bool alive(int f) const { return live_distance_[f] != kDead; }
  bool walk_silhouette(int face, int edge, const Vec3& w);

  static constexpr double kDead = 1e300;
  std::vector<Vec3> vertices_;
  std::vector<EpaFace> faces_;
  // Each face's distance, kDead once removed: the nearest-face scan reads
  // only this dense array.
  std::vector<double> live_distance_;
  // Scratch for expand(): the horizon as (face, edge), the walk's stack, and
  // for each vertex the new face whose horizon edge starts there.
  std::vector<std::pair<int, int>> horizon_;
  std::vector<std::pair<int, int>> stack_;
  std::vector<int> new_face_from_;
  double scale_ = 1.0;
};

}  // namespace mirsplan

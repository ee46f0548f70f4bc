#include "narrow_phase/epa_polytope.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mirsplan {

bool EpaPolytope::reset(const Vec3 tetrahedron[4]) {
  vertices_.assign(tetrahedron, tetrahedron + 4);
  faces_.clear();
  live_distance_.clear();
  std::fill(new_face_from_.begin(), new_face_from_.end(), -1);  // an aborted expand may leave marks
  const Vec3 interior = 0.25 * (vertices_[0] + vertices_[1] + vertices_[2] + vertices_[3]);
  scale_ = 0.0;
  for (const Vec3& p : vertices_) scale_ = std::max(scale_, (p - interior).norm());
  const double volume = (vertices_[1] - vertices_[0])
                            .dot((vertices_[2] - vertices_[0]).cross(vertices_[3] - vertices_[0]));
  if (!(std::abs(volume) > 1e-12 * scale_ * scale_ * scale_)) return false;
  // With positive volume, faces (0,2,1), (0,1,3), (0,3,2), (1,2,3) face outwards.
  if (volume < 0) std::swap(vertices_[2], vertices_[3]);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f)
    if (!make_face(t[0], t[1], t[2])) return false;
  // The tetrahedron's adjacency, worked out once from those four faces:
  // edge e of face i meets edge kEdge[i][e] of face kFace[i][e].
  static constexpr int kFace[4][3] = {{2, 3, 1}, {0, 3, 2}, {1, 3, 0}, {0, 2, 1}};
  static constexpr int kEdge[4][3] = {{2, 0, 0}, {2, 2, 0}, {2, 1, 0}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i)
    for (int e = 0; e < 3; ++e)
      faces_[i].adjacent[e] = kFace[i][e], faces_[i].adjacent_edge[e] = kEdge[i][e];
  return true;
}

bool EpaPolytope::make_face(int a, int b, int c) {
  EpaFace face{{a, b, c}, {-1, -1, -1}, {-1, -1, -1}, Vec3::Zero(), 0.0};
  const Vec3 n = (vertices_[b] - vertices_[a]).cross(vertices_[c] - vertices_[a]);
  const double length = n.norm();
  if (!(length > 0.0)) return false;
  face.normal = n * (1.0 / length);
  face.distance = face.normal.dot(vertices_[a]);
  faces_.push_back(face);
  live_distance_.push_back(face.distance);
  return true;
}

int EpaPolytope::nearest_face() const {
  int best = -1;
  double best_distance = kDead;
  const int n = static_cast<int>(live_distance_.size());
  for (int i = 0; i < n; ++i)
    if (live_distance_[i] < best_distance) best_distance = live_distance_[i], best = i;
  return best;
}

// Depth-first over the faces visible from w, entered through `edge` of
// `face`; a face that w does not see contributes that edge to the horizon.
bool EpaPolytope::walk_silhouette(int start_face, int start_edge, const Vec3& w) {
  stack_.clear();
  stack_.emplace_back(start_face, start_edge);
  const double eps = 1e-13 * scale_;
  while (!stack_.empty()) {
    const auto [f, e] = stack_.back();
    stack_.pop_back();
    if (!alive(f)) continue;
    const EpaFace& face = faces_[f];
    if (face.normal.dot(w) - face.distance <= eps) {
      horizon_.emplace_back(f, e);
      continue;
    }
    kill(f);
    for (int k = 2; k >= 1; --k) {
      const int edge = (e + k) % 3;
      if (face.adjacent[edge] < 0) return false;
      stack_.emplace_back(face.adjacent[edge], face.adjacent_edge[edge]);
    }
  }
  return true;
}

bool EpaPolytope::expand(int seen, const Vec3& w) {
  const int wi = static_cast<int>(vertices_.size());
  vertices_.push_back(w);
  horizon_.clear();
  kill(seen);
  for (int e = 0; e < 3; ++e) {
    const EpaFace& s = faces_[seen];
    if (!walk_silhouette(s.adjacent[e], s.adjacent_edge[e], w)) return false;
  }
  if (horizon_.size() < 3) return false;
  if (new_face_from_.size() < vertices_.size()) new_face_from_.resize(2 * vertices_.size(), -1);
  // One new face per horizon edge: the edge reversed, closed by w.
  const int first = static_cast<int>(faces_.size());
  for (const auto& [f, e] : horizon_) {
    const int a = faces_[f].v[(e + 1) % 3], b = faces_[f].v[e];
    if (!make_face(a, b, wi)) return false;
    const int nf = static_cast<int>(faces_.size()) - 1;
    faces_[nf].adjacent[0] = f, faces_[nf].adjacent_edge[0] = e;
    faces_[f].adjacent[e] = nf, faces_[f].adjacent_edge[e] = 0;
    if (new_face_from_[a] >= first) return false;  // pinched horizon: a starts two edges
    new_face_from_[a] = nf;
  }
  // Link the new faces to each other: edge (b, w) of one meets (w, b) of the
  // one whose horizon edge starts at b.
  const int last = static_cast<int>(faces_.size());
  bool ok = true;
  for (int i = first; i < last && ok; ++i) {
    const int j = new_face_from_[faces_[i].v[1]];
    if (j < first || faces_[j].adjacent[2] >= 0)
      ok = false;
    else
      faces_[i].adjacent[1] = j, faces_[i].adjacent_edge[1] = 2, faces_[j].adjacent[2] = i,
      faces_[j].adjacent_edge[2] = 1;
  }
  for (int i = first; i < last; ++i) new_face_from_[faces_[i].v[0]] = -1;
  return ok;
}

}  // namespace mirsplan

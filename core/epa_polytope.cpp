#include "core/epa_polytope.h"

#include <cmath>
#include <limits>

namespace mirsplan {

bool EpaPolytope::reset(const Vec3 tetrahedron[4]) {
  vertices_.assign(tetrahedron, tetrahedron + 4);
  faces_.clear();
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
  // Adjacency by matching each directed edge with its reverse.
  for (auto& a : faces_)
    for (int e = 0; e < 3; ++e)
      for (std::size_t j = 0; j < faces_.size(); ++j)
        for (int k = 0; k < 3; ++k)
          if (faces_[j].v[k] == a.v[(e + 1) % 3] && faces_[j].v[(k + 1) % 3] == a.v[e])
            a.adjacent[e] = static_cast<int>(j);
  return true;
}

bool EpaPolytope::make_face(int a, int b, int c) {
  EpaFace face{{a, b, c}, {-1, -1, -1}, Vec3::Zero(), 0.0, true};
  const Vec3 n = (vertices_[b] - vertices_[a]).cross(vertices_[c] - vertices_[a]);
  const double length = n.norm();
  if (!(length > 0.0)) return false;
  face.normal = n / length;
  face.distance = face.normal.dot(vertices_[a]);
  faces_.push_back(face);
  return true;
}

int EpaPolytope::nearest_face() const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < faces_.size(); ++i)
    if (faces_[i].alive && faces_[i].distance < best_distance)
      best_distance = faces_[i].distance, best = static_cast<int>(i);
  return best;
}

// The edge of face f that runs from a to b, or -1.
int EpaPolytope::edge_of(int f, int a, int b) const {
  for (int k = 0; k < 3; ++k)
    if (faces_[f].v[k] == a && faces_[f].v[(k + 1) % 3] == b) return k;
  return -1;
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
    EpaFace& face = faces_[f];
    if (!face.alive) continue;
    if (face.normal.dot(w - vertices_[face.v[0]]) <= eps) {
      horizon_.emplace_back(f, e);
      continue;
    }
    face.alive = false;
    for (int k = 2; k >= 1; --k) {
      const int edge = (e + k) % 3;
      const int neighbour = face.adjacent[edge];
      const int back = edge_of(neighbour, face.v[(edge + 1) % 3], face.v[edge]);
      if (back < 0) return false;
      stack_.emplace_back(neighbour, back);
    }
  }
  return true;
}

bool EpaPolytope::expand(int seen, const Vec3& w) {
  const int wi = static_cast<int>(vertices_.size());
  vertices_.push_back(w);
  horizon_.clear();
  EpaFace& start = faces_[seen];
  start.alive = false;
  const EpaFace seen_face = start;  // faces_ grows below; keep a copy
  for (int e = 0; e < 3; ++e) {
    const int neighbour = seen_face.adjacent[e];
    const int back = edge_of(neighbour, seen_face.v[(e + 1) % 3], seen_face.v[e]);
    if (back < 0 || !walk_silhouette(neighbour, back, w)) return false;
  }
  if (horizon_.size() < 3) return false;
  // One new face per horizon edge: the edge reversed, closed by w.
  const int first = static_cast<int>(faces_.size());
  for (const auto& [f, e] : horizon_) {
    const int a = faces_[f].v[(e + 1) % 3], b = faces_[f].v[e];
    if (!make_face(a, b, wi)) return false;
    faces_.back().adjacent[0] = f;
    faces_[f].adjacent[e] = static_cast<int>(faces_.size()) - 1;
  }
  // Link the new faces to each other: edge (b, w) of one meets (w, a) of the next.
  const int last = static_cast<int>(faces_.size());
  for (int i = first; i < last; ++i) {
    for (int j = first; j < last; ++j) {
      if (faces_[j].v[0] != faces_[i].v[1]) continue;
      if (faces_[i].adjacent[1] >= 0 || faces_[j].adjacent[2] >= 0) return false;  // pinched horizon
      faces_[i].adjacent[1] = j;
      faces_[j].adjacent[2] = i;
    }
  }
  for (int i = first; i < last; ++i)
    if (faces_[i].adjacent[1] < 0 || faces_[i].adjacent[2] < 0) return false;
  return true;
}

}  // namespace mirsplan

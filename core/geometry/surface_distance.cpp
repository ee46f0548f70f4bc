// The signed distance to a closed triangle surface (surface_distance.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include <mirsplan/surface_distance.h>

namespace mirsplan {
namespace {

constexpr int kLeafFaces = 4;

double box_distance2(const Box& b, const Vec3& p) {
  const Vec3 d = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return d.squaredNorm();
}

double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) : vertices_(mesh.vertices) {
  const bool inward = signed_volume(mesh) < 0;
  faces_.reserve(mesh.triangles.size());
  vertex_normal_.assign(vertices_.size(), Vec3::Zero());
  std::unordered_map<std::uint64_t, Vec3> edge_sum;
  const auto edge_key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  for (std::array<int, 3> t : mesh.triangles) {
    if (inward) std::swap(t[1], t[2]);
    Face f;
    f.v = t;
    const Vec3 &a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    f.normal = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      vertex_normal_[t[k]] +=
          corner_angle(vertices_[t[k]], vertices_[t[(k + 1) % 3]], vertices_[t[(k + 2) % 3]]) *
          f.normal;
      edge_sum.try_emplace(edge_key(t[k], t[(k + 1) % 3]), Vec3::Zero()).first->second += f.normal;
    }
    faces_.push_back(f);
  }
  for (Face& f : faces_)
    for (int k = 0; k < 3; ++k) f.edge_normal[k] = edge_sum[edge_key(f.v[k], f.v[(k + 1) % 3])];
  bounds_ = Box::empty();
  for (const Vec3& v : vertices_) bounds_.extend(v);
  nodes_.reserve(2 * faces_.size() / kLeafFaces + 1);
  if (!faces_.empty()) build(0, static_cast<int>(faces_.size()));
}

// Median split of faces_[first, first + count) along their centroids'
// longest extent, in place; the left child follows its parent, so a node
// needs only its right child's index.
int SurfaceDistance::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  // Three times the centroid: only its order matters.
  const auto centroid = [&](const Face& f) {
    return Vec3(vertices_[f.v[0]] + vertices_[f.v[1]] + vertices_[f.v[2]]);
  };
  Box box = Box::empty(), centres = Box::empty();
  for (int i = first; i < first + count; ++i) {
    for (int v : faces_[i].v) box.extend(vertices_[v]);
    centres.extend(centroid(faces_[i]));
  }
  nodes_[index].box = box;
  if (count <= kLeafFaces) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  centres.extent().maxCoeff(&axis);
  const int half = count / 2;
  const auto begin = faces_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](const Face& a, const Face& b) {
    return centroid(a)[axis] < centroid(b)[axis];
  });
  build(first, half);
  const int right = build(first + half, count - half);
  nodes_[index].right = right;
  return index;
}

// The nearest point's region by Voronoi tests on the barycentric terms
// (Ericson, Real-Time Collision Detection, 5.1.5), and that region's normal.
Vec3 SurfaceDistance::nearest(const Face& f, const Vec3& p, Vec3& pseudo_normal) const {
  const Vec3 &a = vertices_[f.v[0]], &b = vertices_[f.v[1]], &c = vertices_[f.v[2]];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) {
    pseudo_normal = vertex_normal_[f.v[0]];
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) {
    pseudo_normal = vertex_normal_[f.v[1]];
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    pseudo_normal = f.edge_normal[0];
    return a + d1 / (d1 - d3) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) {
    pseudo_normal = vertex_normal_[f.v[2]];
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    pseudo_normal = f.edge_normal[2];
    return a + d2 / (d2 - d6) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    pseudo_normal = f.edge_normal[1];
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double scale = 1 / (va + vb + vc);
  pseudo_normal = f.normal;
  return a + ab * (vb * scale) + ac * (vc * scale);
}

double SurfaceDistance::operator()(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_normal = Vec3::Zero(), best_point = Vec3::Zero();
  if (nodes_.empty()) return best;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_distance2(node.box, p) >= best) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        Vec3 normal;
        const Vec3 q = nearest(faces_[i], p, normal);
        const double d2 = (p - q).squaredNorm();
        if (d2 < best) {
          best = d2;
          best_normal = normal;
          best_point = q;
        }
      }
      continue;
    }
    const int left = static_cast<int>(&node - nodes_.data()) + 1;
    const double dl = box_distance2(nodes_[left].box, p),
                 dr = box_distance2(nodes_[node.right].box, p);
    // The nearer child is searched first: pushed last.
    if (dl < dr) {
      stack[top++] = node.right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = node.right;
    }
  }
  return best_normal.dot(p - best_point) < 0 ? -std::sqrt(best) : std::sqrt(best);
}

}  // namespace mirsplan

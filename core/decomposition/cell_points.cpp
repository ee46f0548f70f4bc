#include "decomposition/cell_points.h"

#include <algorithm>

namespace mirsplan::decomposition {

bool lexicographic_less(const Vec3& a, const Vec3& b) {
  return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
}

namespace {

// A triangle clipped by six half-spaces has at most 9 corners.
struct Polygon {
  Vec3 corners[12];
  int size = 0;
};

// Where segment (a, b) crosses coordinate `axis` = value, computed from the
// segment's endpoints in a fixed order so that the two triangles sharing the
// edge get the same point, and put exactly on the plane.
Vec3 crossing_point(const Vec3& a, const Vec3& b, int axis, double value) {
  const Vec3& p = lexicographic_less(a, b) ? a : b;
  const Vec3& q = lexicographic_less(a, b) ? b : a;
  const double t = (value - p[axis]) / (q[axis] - p[axis]);
  Vec3 point = p + t * (q - p);
  point[axis] = value;
  return point;
}

// Keeps the side where sign * (x[axis] - value) >= 0 (Sutherland-Hodgman).
void clip(const Polygon& in, int axis, double value, double sign, Polygon& out) {
  out.size = 0;
  for (int k = 0; k < in.size; ++k) {
    const Vec3& a = in.corners[k];
    const Vec3& b = in.corners[(k + 1) % in.size];
    const bool a_in = sign * (a[axis] - value) >= 0;
    const bool b_in = sign * (b[axis] - value) >= 0;
    if (a_in) out.corners[out.size++] = a;
    if (a_in != b_in) out.corners[out.size++] = crossing_point(a, b, axis, value);
  }
}

}  // namespace

std::vector<int> triangles_meeting(const std::vector<int>& candidates,
                                   const std::vector<Box>& triangle_bounds, const Box& cell) {
  std::vector<int> result;
  for (int t : candidates)
    if (triangle_bounds[t].overlaps(cell)) result.push_back(t);
  return result;
}

void clip_triangle(const TriangleMesh& mesh, int t, const Box& cell, std::vector<Vec3>& out) {
  Polygon polygon, scratch;
  const auto& tri = mesh.triangles[t];
  for (int k = 0; k < 3; ++k) polygon.corners[k] = mesh.vertices[tri[k]];
  polygon.size = 3;
  for (int axis = 0; axis < 3 && polygon.size > 0; ++axis) {
    clip(polygon, axis, cell.min[axis], 1.0, scratch);
    clip(scratch, axis, cell.max[axis], -1.0, polygon);
  }
  out.insert(out.end(), polygon.corners, polygon.corners + polygon.size);
}

}  // namespace mirsplan::decomposition

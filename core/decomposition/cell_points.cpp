#include "decomposition/cell_points.h"

#include <algorithm>
#include <array>

namespace mirsplan::decomposition {
namespace {

// A triangle clipped by six half-spaces has at most 9 corners.
using Polygon = std::vector<Vec3>;

bool lexicographic_less(const Vec3& a, const Vec3& b) {
  return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
}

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
void clip(Polygon& polygon, int axis, double value, double sign, Polygon& scratch) {
  scratch.clear();
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = polygon[k];
    const Vec3& b = polygon[(k + 1) % n];
    const bool a_in = sign * (a[axis] - value) >= 0;
    const bool b_in = sign * (b[axis] - value) >= 0;
    if (a_in) scratch.push_back(a);
    if (a_in != b_in) scratch.push_back(crossing_point(a, b, axis, value));
  }
  polygon.swap(scratch);
}

}  // namespace

std::vector<int> triangles_meeting(const std::vector<int>& candidates,
                                   const std::vector<Box>& triangle_bounds, const Box& cell) {
  std::vector<int> result;
  for (int t : candidates)
    if (triangle_bounds[t].overlaps(cell)) result.push_back(t);
  return result;
}

std::vector<Vec3> cell_points(const TriangleMesh& mesh, const std::vector<int>& triangles,
                              const Box& cell, const ColumnGrid& grid) {
  std::vector<Vec3> points;
  Polygon polygon, scratch;
  for (int t : triangles) {
    const auto& tri = mesh.triangles[t];
    polygon.assign({mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]});
    for (int axis = 0; axis < 3 && !polygon.empty(); ++axis) {
      clip(polygon, axis, cell.min[axis], 1.0, scratch);
      if (!polygon.empty()) clip(polygon, axis, cell.max[axis], -1.0, scratch);
    }
    points.insert(points.end(), polygon.begin(), polygon.end());
  }
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? cell.max.x() : cell.min.x(),
                 (corner & 2) ? cell.max.y() : cell.min.y(),
                 (corner & 4) ? cell.max.z() : cell.min.z());
    if (grid.contains(p)) points.push_back(p);
  }
  std::sort(points.begin(), points.end(), lexicographic_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace mirsplan::decomposition

#include "narrow_phase/gjk_simplex.h"

#include <cmath>
#include <limits>

namespace mirsplan {
namespace {

// Closest point of segment ab to the origin; keeps the vertices it depends on.
Vec3 closest_on_segment(const Vec3& a, const Vec3& b, Vec3* out, int* n) {
  const Vec3 ab = b - a;
  const double denom = ab.squaredNorm();
  const double t = denom > 0.0 ? -a.dot(ab) / denom : 0.0;
  if (t <= 0.0) return out[0] = a, *n = 1, a;
  if (t >= 1.0) return out[0] = b, *n = 1, b;
  out[0] = a, out[1] = b, *n = 2;
  return a + t * ab;
}

// Closest point of triangle abc to the origin by Voronoi regions.
Vec3 closest_on_triangle(const Vec3& a, const Vec3& b, const Vec3& c, Vec3* out, int* n) {
  const Vec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return out[0] = a, *n = 1, a;
  const Vec3 bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return out[0] = b, *n = 1, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    out[0] = a, out[1] = b, *n = 2;
    return a + d1 / (d1 - d3) * ab;
  }
  const Vec3 cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return out[0] = c, *n = 1, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    out[0] = a, out[1] = c, *n = 2;
    return a + d2 / (d2 - d6) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    out[0] = b, out[1] = c, *n = 2;
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closest_on_segment(a, b, out, n);  // degenerate triangle
  out[0] = a, out[1] = b, out[2] = c, *n = 3;
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

// True when the origin and point d lie strictly on opposite sides of plane abc.
bool origin_outside_face(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 normal = (b - a).cross(c - a);
  const double sign_origin = -a.dot(normal);
  const double sign_d = (d - a).dot(normal);
  return sign_origin * sign_d < 0.0;
}

}  // namespace

Vec3 Simplex::reduce_to_closest() {
  Vec3 out[4];
  int n = 0;
  Vec3 closest;
  switch (size) {
    case 1:
      return points[0];
    case 2:
      closest = closest_on_segment(points[0], points[1], out, &n);
      break;
    case 3:
      closest = closest_on_triangle(points[0], points[1], points[2], out, &n);
      break;
    default: {
      const Vec3 &a = points[0], &b = points[1], &c = points[2], &d = points[3];
      const Vec3* faces[4][4] = {
          {&a, &b, &c, &d}, {&a, &c, &d, &b}, {&a, &d, &b, &c}, {&b, &d, &c, &a}};
      // A flat tetrahedron has no inside: take the nearest of its faces.
      const double volume = std::abs((b - a).dot((c - a).cross(d - a)));
      const double scale = (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm();
      const bool flat = volume <= 1e-14 * scale * std::sqrt(scale);
      double best = std::numeric_limits<double>::infinity();
      bool outside_any = false;
      for (auto& f : faces) {
        if (!flat && !origin_outside_face(*f[0], *f[1], *f[2], *f[3])) continue;
        outside_any = true;
        Vec3 face_out[3];
        int face_n = 0;
        const Vec3 q = closest_on_triangle(*f[0], *f[1], *f[2], face_out, &face_n);
        if (q.squaredNorm() < best) {
          best = q.squaredNorm(), closest = q, n = face_n;
          for (int i = 0; i < face_n; ++i) out[i] = face_out[i];
        }
      }
      if (!outside_any) return Vec3::Zero();  // origin inside: keep the tetrahedron
    }
  }
  for (int i = 0; i < n; ++i) points[i] = out[i];
  size = n;
  return closest;
}

}  // namespace mirsplan

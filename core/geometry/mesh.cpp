#include <algorithm>

#include <mirsplan/mesh.h>

namespace mirsplan {

double signed_volume(const TriangleMesh& mesh) {
  // Sum of the signed tetrahedra (origin, a, b, c); summed about the first
  // vertex rather than the origin to keep far-from-origin meshes accurate.
  if (mesh.vertices.empty()) return 0.0;
  const Vec3& o = mesh.vertices.front();
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - o;
    const Vec3 b = mesh.vertices[t[1]] - o;
    const Vec3 c = mesh.vertices[t[2]] - o;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

Box bounds(const TriangleMesh& mesh) {
  Box box = Box::empty();
  for (const Vec3& v : mesh.vertices) box.extend(v);
  return box;
}

void flip_orientation(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace mirsplan

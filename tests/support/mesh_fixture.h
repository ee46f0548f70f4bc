// Surfaces with known volumes and the STL bytes of any surface: fixtures for
// the decomposition, the readers and the import.
#pragma once

#include <functional>
#include <string>

#include <mirsplan/mesh.h>

namespace mirsplan::testing_support {

// The box [lo, hi]: 8 corners (corner c takes hi on axis a when bit a is
// set), 12 outward triangles.
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi);
// An icosahedron subdivided `levels` times, its vertices on the sphere.
TriangleMesh sphere_mesh(double radius, int levels);

// A tube of `radius` around the curve centre(s), s in [0, 1]: `rings` rings
// of `sides` vertices, each ring across the curve's tangent (its frame from
// `up` projected off the tangent). Closed by flat caps at both ends, or, when
// `loop`, by joining the last ring to the first (centre(1) == centre(0)).
TriangleMesh tube_mesh(const std::function<Vec3(double)>& centre, double radius, int rings,
                       int sides, const Vec3& up, bool loop = false);

// Binary STL (`header` in the 80-byte header; coordinates as floats) and
// ASCII STL of the mesh's triangles; normals left zero, as readers recompute them.
std::string binary_stl(const TriangleMesh& mesh, const std::string& header = "");
std::string ascii_stl(const TriangleMesh& mesh, const std::string& name = "mesh");

}  // namespace mirsplan::testing_support

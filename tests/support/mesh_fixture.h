// Surfaces with known volumes and the STL bytes of any surface: fixtures for
// the decomposition, the readers and the import.
#pragma once

#include <string>

#include <mirsplan/mesh.h>

namespace mirsplan::testing_support {

// The box [lo, hi]: 8 corners (corner c takes hi on axis a when bit a is
// set), 12 outward triangles.
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi);
// An icosahedron subdivided `levels` times, its vertices on the sphere.
TriangleMesh sphere_mesh(double radius, int levels);

// Binary STL (`header` in the 80-byte header; coordinates as floats) and
// ASCII STL of the mesh's triangles; normals left zero, as readers recompute them.
std::string binary_stl(const TriangleMesh& mesh, const std::string& header = "");
std::string ascii_stl(const TriangleMesh& mesh, const std::string& name = "mesh");

}  // namespace mirsplan::testing_support

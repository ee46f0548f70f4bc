// A closed triangle surface: an organ as a mesh file or a labelmap gives it.
// Triangles index `vertices`; they are oriented outward (counter-clockwise seen
// from outside) when signed_volume() > 0.
#pragma once

#include <array>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// The enclosed volume by the divergence theorem; negative when the triangles
// face inward. Exact for a closed surface.
double signed_volume(const TriangleMesh& mesh);
Box bounds(const TriangleMesh& mesh);
// Reverses every triangle (inward <-> outward).
void flip_orientation(TriangleMesh& mesh);

}  // namespace mirsplan

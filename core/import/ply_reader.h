// PLY (Turk's polygon file format: ascii, binary_little_endian and
// binary_big_endian 1.0), read by the project itself rather than by Assimp:
// Assimp 5.2's PLY reader aborts the process, or reads and writes out of
// bounds, on malformed files (found by tests/fuzz). Only the vertex positions
// and the faces are kept; every count in the header is checked against the
// bytes that follow before anything is allocated for it.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace mirsplan {

struct PlyMesh {
  std::vector<std::array<float, 3>> vertices;  // single precision, as STL and OBJ give them
  std::vector<std::array<int, 3>> triangles;   // polygons fanned from their first corner
};

// Throws AnatomyFileError naming what is wrong.
PlyMesh read_ply(const std::string& bytes);

}  // namespace mirsplan

// STL, binary and ASCII, read by the project itself (as PLY is, ply_reader.h):
// a binary file is 80 bytes of header, a little-endian uint32 count and 50
// bytes a triangle; an ASCII file is "solid" ... "endsolid" blocks of
// "facet normal / outer loop / vertex x3 / endloop / endfacet". The normals
// are not used: the corners' order gives each triangle's side.
#pragma once

#include <string>

#include "import/triangle_soup.h"

namespace mirsplan {

// Throws AnatomyFileError naming what is wrong, with the line for ASCII.
TriangleSoup read_stl(const std::string& bytes);

}  // namespace mirsplan

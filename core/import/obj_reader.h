// Wavefront OBJ, read by the project itself rather than by Assimp (whose
// 5.2.5 reader leaks memory on some malformed files, which a server taking
// uploads cannot afford; tests/fuzz/README.md). Only "v" and
// "f" statements matter: a face's corners may be "i", "i/t", "i//n" or
// "i/t/n", negative indices count back from the last vertex, and a polygon
// is fanned from its first corner. Every other statement (vt, vn, g, o, s,
// usemtl, l, ...) is skipped; a backslash at a line's end continues it.
#pragma once

#include <string>

#include "import/triangle_soup.h"

namespace mirsplan {

// Throws AnatomyFileError naming what is wrong and on which line.
TriangleSoup read_obj(const std::string& bytes);

}  // namespace mirsplan

// A mesh file as the candidates.surface of a port search request.
#pragma once

#include <string>

#include <mirsplan/api/documents.h>

namespace mirsplan::cli {

// {"vertices": [...], "triangles": [...]} from an STL, OBJ or PLY file, in
// the scene's frame: a file with a SPACE=RAS note (3D Slicer) is turned into
// LPS, as scene-import does. Throws std::runtime_error naming the file.
api::json surface_document(const std::string& path);

}  // namespace mirsplan::cli

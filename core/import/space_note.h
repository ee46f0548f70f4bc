// The SPACE=RAS / SPACE=LPS note 3D Slicer writes into a mesh file's header:
// the 80-byte header of a binary STL, the "solid" line of an ASCII STL, the
// leading "#" comments of an OBJ, the "comment" lines of a PLY header.
#pragma once

#include <optional>
#include <string>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {

// "RAS" or "LPS" when the header carries the note; nullopt otherwise.
std::optional<std::string> mesh_space_note(const std::string& bytes, MeshFormat format);

// The note within one piece of header text (case-insensitive "SPACE=" then
// RAS or LPS).
std::optional<std::string> space_note_in(const std::string& text);

}  // namespace mirsplan

#include "clients/cli/surface_file.h"

#include <fstream>
#include <stdexcept>

#include <mirsplan/anatomy_files.h>

#include "clients/cli/files.h"

namespace mirsplan::cli {

api::json surface_document(const std::string& path) {
  const auto format = mesh_format_of(path);
  if (!format) throw std::runtime_error("--surface: " + path + " is not .stl, .obj or .ply");
  if (!std::ifstream(path, std::ios::binary))
    throw std::runtime_error("--surface: cannot read file '" + path + "'");
  MeshFile file;
  try {
    file = read_mesh(read_text_file(path), *format);
  } catch (const AnatomyFileError& e) {
    throw std::runtime_error("--surface: " + path + ": " + e.what());
  }
  const double flip = file.space && *file.space == "RAS" ? -1.0 : 1.0;
  api::json vertices = api::json::array(), triangles = api::json::array();
  for (const Vec3& v : file.mesh.vertices) vertices.push_back({flip * v.x(), flip * v.y(), v.z()});
  for (const auto& t : file.mesh.triangles) triangles.push_back({t[0], t[1], t[2]});
  return {{"vertices", std::move(vertices)}, {"triangles", std::move(triangles)}};
}

}  // namespace mirsplan::cli

// core's mesh reader (read_mesh, through Assimp) from bytes in memory. The
// first byte picks the format (STL, OBJ, PLY), the rest is the file. Beyond
// "no crash": a mesh that is returned has triangles, every index in range and
// every vertex finite, as anatomy_files.h promises (else AnatomyFileError).
// MIRSPLAN_FUZZ_MESH_FORMATS (e.g. "stl,obj") leaves the other formats out,
// to fuzz those while another format has an open finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <mirsplan/anatomy_files.h>

#include "fuzz_support.h"

using namespace mirsplan;
using fuzz::finding;

namespace {

bool format_chosen(int index) {
  static const std::string chosen = [] {
    const char* env = std::getenv("MIRSPLAN_FUZZ_MESH_FORMATS");
    return std::string(env ? env : "stl,obj,ply");
  }();
  const char* names[] = {"stl", "obj", "ply"};
  return chosen.find(names[index]) != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const MeshFormat formats[] = {MeshFormat::stl, MeshFormat::obj, MeshFormat::ply};
  if (!format_chosen(data[0] % 3)) return -1;
  const MeshFormat format = formats[data[0] % 3];
  MeshFile file;
  try {
    file = read_mesh(fuzz::text_of(data + 1, size - 1), format);
  } catch (const AnatomyFileError&) {
    return 0;
  }
  const TriangleMesh& mesh = file.mesh;
  if (mesh.triangles.empty()) finding("read_mesh returned a mesh without triangles");
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i < 0 || i >= n) finding("read_mesh returned a triangle index out of range");
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) finding("read_mesh returned a vertex that is not finite");
  if (file.space && *file.space != "RAS" && *file.space != "LPS")
    finding("read_mesh returned a space other than RAS or LPS: " + *file.space);
  (void)signed_volume(mesh);
  (void)bounds(mesh);
  return 0;
}

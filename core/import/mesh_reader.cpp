// read_mesh: STL, OBJ and PLY through the project's own readers
// (stl_reader.h, obj_reader.h, ply_reader.h), then identical corners joined.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <mirsplan/anatomy_files.h>

#include "import/obj_reader.h"
#include "import/ply_reader.h"
#include "import/space_note.h"
#include "import/stl_layout.h"
#include "import/stl_reader.h"

namespace mirsplan {
namespace {

const char* hint(MeshFormat format) {
  switch (format) {
    case MeshFormat::stl:
      return "stl";
    case MeshFormat::obj:
      return "obj";
    case MeshFormat::ply:
      return "ply";
  }
  return "";
}

std::string upper_name(MeshFormat format) {
  std::string name = hint(format);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

bool starts_as_ascii_stl(const std::string& bytes) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || bytes.size() - first < 5) return false;
  std::string word = bytes.substr(first, 5);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "solid";
}

// A file that is neither a whole binary STL nor starts like an ASCII one is a
// truncated (or padded) binary STL; say so, with the sizes.
void check_stl_layout(const std::string& bytes) {
  if (stl_is_binary(bytes) || starts_as_ascii_stl(bytes)) return;
  if (bytes.size() < kStlHeaderBytes + 4) {
    throw AnatomyFileError("not an STL file: " + std::to_string(bytes.size()) +
                           " bytes is shorter than a binary STL's 84-byte header, and it does not "
                           "begin with \"solid\" as an ASCII STL does");
  }
  const std::uint64_t triangles = stl_announced_triangles(bytes);
  throw AnatomyFileError(
      "binary STL of the wrong size: its header announces " + std::to_string(triangles) +
      " triangles (" + std::to_string(kStlHeaderBytes + 4 + kStlTriangleBytes * triangles) +
      " bytes), the file has " + std::to_string(bytes.size()) + " bytes (truncated?)");
}

// Joins vertices by their exact float position.
class VertexJoiner {
 public:
  int id(float x, float y, float z) {
    // +0.0f turns -0 into +0, so the two zeros join.
    const float xyz[3] = {x + 0.0f, y + 0.0f, z + 0.0f};
    Key key;
    std::memcpy(key.bits, xyz, sizeof xyz);
    const auto [it, added] = ids_.try_emplace(key, static_cast<int>(vertices.size()));
    if (added) vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    return it->second;
  }
  std::vector<Vec3> vertices;

 private:
  struct Key {
    std::uint32_t bits[3];
    bool operator==(const Key& o) const {
      return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
    }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.bits[0];
      h = h * 0x9E3779B97F4A7C15ull ^ k.bits[1];
      h = h * 0x9E3779B97F4A7C15ull ^ k.bits[2];
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Key, int, Hash> ids_;
};

void check_finite(const Corner& p) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw AnatomyFileError("a vertex has a non-finite coordinate (NaN or infinite)");
}

// The corners joined into vertices in the order they first appear, as
// Assimp's JoinIdenticalVertices did before these readers replaced it.
TriangleMesh joined(const TriangleSoup& soup) {
  for (const auto& triangle : soup)
    for (const Corner& p : triangle) check_finite(p);
  VertexJoiner joiner;
  TriangleMesh mesh;
  for (const auto& triangle : soup) {
    std::array<int, 3> t;
    for (int c = 0; c < 3; ++c) t[c] = joiner.id(triangle[c][0], triangle[c][1], triangle[c][2]);
    // A triangle with a repeated corner has no area and no volume.
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    mesh.triangles.push_back(t);
  }
  mesh.vertices = std::move(joiner.vertices);
  return mesh;
}

// The PLY reader's mesh, its vertices joined in the file's order.
TriangleMesh joined(const PlyMesh& ply) {
  VertexJoiner joiner;
  std::vector<int> ids(ply.vertices.size());
  for (std::size_t v = 0; v < ply.vertices.size(); ++v)
    ids[v] = joiner.id(ply.vertices[v][0], ply.vertices[v][1], ply.vertices[v][2]);
  TriangleMesh mesh;
  for (const auto& corners : ply.triangles) {
    const std::array<int, 3> t = {ids[corners[0]], ids[corners[1]], ids[corners[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    mesh.triangles.push_back(t);
  }
  mesh.vertices = std::move(joiner.vertices);
  return mesh;
}

}  // namespace

std::optional<MeshFormat> mesh_format_of(const std::string& filename) {
  const std::size_t dot = filename.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = filename.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "stl") return MeshFormat::stl;
  if (ext == "obj") return MeshFormat::obj;
  if (ext == "ply") return MeshFormat::ply;
  return std::nullopt;
}

MeshFile read_mesh(const std::string& bytes, MeshFormat format) {
  if (bytes.empty()) throw AnatomyFileError("the file is empty");
  if (format == MeshFormat::stl) check_stl_layout(bytes);
  if (format == MeshFormat::ply) {
    MeshFile file;
    file.mesh = joined(read_ply(bytes));
    if (file.mesh.triangles.empty()) throw AnatomyFileError("the PLY file has no triangles");
    file.space = mesh_space_note(bytes, format);
    return file;
  }

  MeshFile file;
  file.mesh = joined(format == MeshFormat::stl ? read_stl(bytes) : read_obj(bytes));
  if (file.mesh.triangles.empty()) {
    throw AnatomyFileError("the " + upper_name(format) + " file has no triangles");
  }
  file.space = mesh_space_note(bytes, format);
  return file;
}

}  // namespace mirsplan

// The import manifest (the "manifest" part of POST /v1/scenes:import, and
// `mirsplan import`): parse_import_manifest, manifest_files, and, for small
// manifests, import_scene with every named file given as a fixed organ: a
// 40 mm cube for a mesh (in the format its extension names), a 6^3-voxel
// NIfTI-1 labelmap holding labels 1, 2 and 5 for a labelmap.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include <mirsplan/anatomy_files.h>
#include <mirsplan/api/documents.h>
#include <mirsplan/api/scene_import.h>

#include "api_checks.h"

using namespace mirsplan;
using namespace mirsplan::api;
using fuzz::finding;

namespace {

// Decomposition costs grow with these; beyond them the manifest is parsed
// but not imported (the limits of the manifest itself are far higher).
constexpr std::size_t kMaxImportObjects = 4;
constexpr int kMaxImportParts = 8;
constexpr int kMaxImportSurfacePoints = 2000;
constexpr double kMinImportResolution = 0.5;  // mm; 0 (automatic) is allowed

bool cheap_to_import(const ImportManifest& m) {
  if (m.objects.size() > kMaxImportObjects) return false;
  for (const ImportObject& o : m.objects) {
    const DecompositionOptions& d = o.decomposition;
    // max_parts 0 is the default, 32 for a solid organ (1024 for a tube).
    if (part_budget(d, OrganShape::solid) > kMaxImportParts ||
        d.surface_points > kMaxImportSurfacePoints)
      return false;
    if (d.resolution != 0 && d.resolution < kMinImportResolution) return false;
  }
  return true;
}

const int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                          {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
double corner(int c, int axis) { return (c >> axis & 1) ? 40.0 : 0.0; }

std::string cube_obj() {
  std::ostringstream out;
  for (int c = 0; c < 8; ++c)
    out << "v " << corner(c, 0) << " " << corner(c, 1) << " " << corner(c, 2) << "\n";
  for (const auto& q : kQuads)
    out << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  return out.str();
}

std::string cube_stl() {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& q : kQuads)
    for (const std::array<int, 3>& tri :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (int c : tri)
        out << "vertex " << corner(c, 0) << " " << corner(c, 1) << " " << corner(c, 2) << "\n";
      out << "endloop\nendfacet\n";
    }
  out << "endsolid cube\n";
  return out.str();
}

std::string cube_ply() {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int c = 0; c < 8; ++c)
    out << corner(c, 0) << " " << corner(c, 1) << " " << corner(c, 2) << "\n";
  for (const auto& q : kQuads)
    out << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return out.str();
}

template <typename T>
void put(std::string& bytes, std::size_t offset, T value) {
  std::memcpy(&bytes[offset], &value, sizeof value);
}

// NIfTI-1, single file, uint8 labels, 2 mm voxels along the sform's diagonal.
std::string labelmap_nii() {
  const int n = 6;
  std::string bytes(352 + n * n * n, '\0');
  put<std::int32_t>(bytes, 0, 348);  // sizeof_hdr
  const std::int16_t dim[8] = {3, n, n, n, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(bytes, 40 + 2 * i, dim[i]);
  put<std::int16_t>(bytes, 70, 2);  // datatype: DT_UINT8
  put<std::int16_t>(bytes, 72, 8);  // bitpix
  const float pixdim[8] = {1, 2, 2, 2, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(bytes, 76 + 4 * i, pixdim[i]);
  put<float>(bytes, 108, 352.0f);    // vox_offset
  bytes[123] = 2;                    // xyzt_units: millimetres
  put<std::int16_t>(bytes, 254, 1);  // sform_code: scanner
  const float srow[3][4] = {{2, 0, 0, -6}, {0, 2, 0, -6}, {0, 0, 2, -6}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(bytes, 280 + 16 * r + 4 * c, srow[r][c]);
  std::memcpy(&bytes[344], "n+1", 4);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const bool inner = i >= 1 && i <= 4 && j >= 1 && j <= 4 && k >= 1 && k <= 4;
        bytes[352 + i + n * (j + n * k)] = static_cast<char>(!inner   ? 0
                                                             : k <= 2 ? 1
                                                             : i <= 2 ? 2
                                                                      : 5);
      }
  return bytes;
}

std::string file_for(const ManifestFile& f) {
  if (f.field == "labelmap") {
    static const std::string nii = labelmap_nii();
    return nii;
  }
  static const std::string obj = cube_obj(), stl = cube_stl(), ply = cube_ply();
  const auto format = mesh_format_of(f.path);
  if (format == MeshFormat::stl) return stl;
  if (format == MeshFormat::ply) return ply;
  return obj;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ImportManifest manifest;
  try {
    manifest = parse_import_manifest(parse_json_text(fuzz::text_of(data, size)));
  } catch (const ValidationError&) {
    return 0;
  }
  const std::vector<ManifestFile> files = manifest_files(manifest);
  if (files.empty()) finding("an accepted manifest names no file");
  if (!cheap_to_import(manifest)) return 0;
  ImportFiles given;
  for (const ManifestFile& f : files) given[f.path] = file_for(f);
  SceneImport result;
  try {
    result = import_scene(manifest, given);
  } catch (const ValidationError&) {
    return 0;  // a label that is absent, an organ out of size: expected
  }
  // What an import makes is a scene document POST /v1/scenes takes as it is.
  try {
    const SceneSpec again = parse_scene(parse_json_text(scene_text(result.scene)));
    if (!fuzz::same_spec(again, result.scene))
      finding("the imported scene does not read back as itself");
    (void)build_scene(again);
  } catch (const ValidationError& e) {
    finding("the imported scene is rejected: " + format_errors(e.errors()));
  }
  return 0;
}

// core's NIfTI reader (read_nifti: NIfTI-1 and -2, plain or gzip) from bytes
// in memory, then the labelmap's surface for the first label when the volume
// is small. A labelmap that is returned must hold dims[0]*dims[1]*dims[2]
// labels and a finite transform.
#include <cstddef>
#include <cstdint>
#include <string>

#include <mirsplan/anatomy_files.h>

#include "fuzz_support.h"

using namespace mirsplan;
using fuzz::finding;

namespace {
// The surface is built only for volumes this small: its cost grows with the
// voxels, which a few header bytes can claim by the billion.
constexpr std::int64_t kMaxSurfaceVoxels = 1 << 15;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  LabelmapFile file;
  try {
    file = read_nifti(fuzz::text_of(data, size));
  } catch (const AnatomyFileError&) {
    return 0;
  }
  const Labelmap& map = file.labelmap;
  std::int64_t voxels = 1;
  for (std::int64_t d : map.dims) {
    if (d <= 0) finding("read_nifti returned a dimension <= 0");
    voxels *= d;
  }
  if (static_cast<std::int64_t>(map.labels.size()) != voxels)
    finding("read_nifti returned " + std::to_string(map.labels.size()) + " labels for " +
            std::to_string(voxels) + " voxels");
  if (!map.voxel_to_world.allFinite())
    finding("read_nifti returned a transform that is not finite");
  if (file.nifti_version != 1 && file.nifti_version != 2)
    finding("read_nifti returned version " + std::to_string(file.nifti_version));
  if (voxels > kMaxSurfaceVoxels) return 0;
  std::int32_t label = 0;
  for (std::int32_t l : map.labels)
    if (l != 0) {
      label = l;
      break;
    }
  if (label == 0) return 0;
  const TriangleMesh surface = label_surface(map, label);
  if (surface.triangles.empty()) finding("label_surface is empty for a label that is present");
  (void)label_voxel_count(map, label);
  return 0;
}

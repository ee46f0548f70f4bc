// A segmentation volume: one integer label a voxel, as a CT labelmap (NIfTI)
// holds it, with the affine from voxel indices to world millimetres.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <mirsplan/mesh.h>

namespace mirsplan {

struct Labelmap {
  std::array<std::int64_t, 3> dims{0, 0, 0};  // voxels along i, j, k
  // (i, j, k, 1) -> world (x, y, z, 1): the centre of voxel (i, j, k).
  Eigen::Matrix4d voxel_to_world = Eigen::Matrix4d::Identity();
  std::vector<std::int32_t> labels;  // i fastest, then j, then k

  std::int32_t at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return labels[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))];
  }
};

// Number of voxels carrying `label`.
std::int64_t label_voxel_count(const Labelmap& map, std::int32_t label);

// The boundary of the union of the voxels carrying `label` (each voxel the
// cell of half a voxel around its centre), as a closed, outward-oriented
// triangle mesh in world coordinates: two triangles per exposed voxel face,
// corners shared. Its volume is exactly voxel count x voxel volume. Empty
// when no voxel carries the label.
TriangleMesh label_surface(const Labelmap& map, std::int32_t label);

}  // namespace mirsplan

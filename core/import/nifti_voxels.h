// NIfTI voxel values -> int32 labels, for every integer and float datatype a
// labelmap may be stored in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mirsplan {

// True for the datatypes nifti_labels() reads (NIfTI's DT_* codes).
bool nifti_label_datatype(int datatype);
// Bytes a voxel of a supported datatype.
int nifti_voxel_bytes(int datatype);

struct VoxelScaling {  // label = slope x stored + inter; slope 0 means none
  double slope = 0.0;
  double inter = 0.0;
};

// The `count` voxels at `data` as labels, byte-swapped when `swap`. Throws
// AnatomyFileError when a value (after scaling) is not an integer or does not
// fit in 32 bits, naming the voxel and its value.
std::vector<std::int32_t> nifti_labels(const char* data, std::int64_t count, int datatype,
                                       bool swap, VoxelScaling scaling);

}  // namespace mirsplan

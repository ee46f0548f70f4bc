// NIfTI files written in memory, field by field with the header structs of
// nifti1.h / nifti2.h (the on-disk layouts): fixtures for the readers'
// tests and the import's.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nifti1.h>

namespace mirsplan::testing_support {

struct Volume {
  std::array<std::int64_t, 3> dims{0, 0, 0};
  std::vector<std::int32_t> labels;
};

// Label 3 inside a ball of `radius` voxels about the centre, 0 elsewhere (i fastest).
Volume ball(std::int64_t nx, std::int64_t ny, std::int64_t nz, double radius);

struct Qform {  // NIfTI's quaternion form
  double b = 0, c = 0, d = 0, qfac = 1;
  Eigen::Vector3d spacing{1, 1, 1}, offset{0, 0, 0};
};

struct Fixture {
  int version = 1;
  int datatype = DT_UINT8;
  Volume volume;
  std::int64_t dim4 = 0;  // 0: a 3-D file
  int sform_code = 0;
  Eigen::Matrix4d sform = Eigen::Matrix4d::Identity();
  int qform_code = 0;
  Qform qform;
  double scl_slope = 0, scl_inter = 0;
  int xyzt_units = 0;          // e.g. NIFTI_UNITS_METER
  std::vector<double> values;  // voxel values to store instead of the labels
};

// The single-file (.nii) bytes; big_endian swaps every field and voxel.
std::string nifti(const Fixture& f, bool big_endian = false);
std::string gzip(const std::string& bytes);

}  // namespace mirsplan::testing_support

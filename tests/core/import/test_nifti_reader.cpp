// NIfTI fixtures written here, field by field, with the header structs of
// nifti1.h / nifti2.h (the on-disk layouts), then read back.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nifti1.h>
#include <nifti2.h>
#include <zlib.h>

#include <mirsplan/anatomy_files.h>

#include "tests/support/nifti_fixture.h"

namespace mirsplan {
namespace {

using testing_support::ball;
using testing_support::Fixture;
using testing_support::gzip;
using testing_support::nifti;
using testing_support::Qform;
using testing_support::Volume;

// Scaled, rotated and translated: a CT's sform.
Eigen::Matrix4d ct_sform() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -1, 0.5).normalized()) *
                            Eigen::Vector3d(0.7, 0.8, 2.5).asDiagonal();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(-180.5, 90.25, -300.0);
  return m;
}

Fixture sform_ball(int version) {
  Fixture f;
  f.version = version;
  f.volume = ball(13, 11, 9, 4.2);
  f.sform_code = NIFTI_XFORM_SCANNER_ANAT;
  f.sform = ct_sform();
  return f;
}

// What a NIfTI-1 header holds of a matrix: its floats.
Eigen::Matrix4d as_floats(const Eigen::Matrix4d& m) { return m.cast<float>().cast<double>(); }

std::string error_of(const std::string& bytes) {
  testing::internal::CaptureStderr();
  std::string what;
  try {
    read_nifti(bytes);
  } catch (const AnatomyFileError& e) {
    what = e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "nifticlib printed";
  if (what.empty()) ADD_FAILURE() << "no AnatomyFileError";
  return what;
}

void expect_same(const LabelmapFile& a, const LabelmapFile& b) {
  EXPECT_EQ(a.nifti_version, b.nifti_version);
  EXPECT_EQ(a.labelmap.dims, b.labelmap.dims);
  EXPECT_EQ(a.labelmap.labels, b.labelmap.labels);
  EXPECT_EQ(a.labelmap.voxel_to_world, b.labelmap.voxel_to_world);
  EXPECT_EQ(a.sform_code, b.sform_code);
  EXPECT_EQ(a.qform_code, b.qform_code);
}

TEST(NiftiReader, FormsInMetresAreScaledToMillimetres) {
  for (int version : {1, 2}) {
    Fixture f = sform_ball(version);
    f.sform = Eigen::Matrix4d::Identity();
    f.sform.topLeftCorner<3, 3>() *= 0.002;  // 2 mm voxels, in metres
    f.sform(0, 3) = 0.1;
    f.xyzt_units = NIFTI_UNITS_METER;
    const LabelmapFile file = read_nifti(nifti(f, version == 2));
    EXPECT_EQ(file.millimetres_per_unit, 1000.0);
    EXPECT_NEAR(file.labelmap.voxel_to_world(0, 0), 2.0, 1e-6);
    EXPECT_NEAR(file.labelmap.voxel_to_world(0, 3), 100.0, 1e-4);
    EXPECT_NEAR(file.sform(0, 0), 0.002, 1e-9);  // the header's own numbers stay as they are
  }
}

TEST(NiftiReader, ABallWithASformLandsWhereTheSformSays) {
  const Fixture f = sform_ball(1);
  const LabelmapFile file = read_nifti(nifti(f));
  EXPECT_EQ(file.nifti_version, 1);
  EXPECT_EQ(file.labelmap.dims, f.volume.dims);
  EXPECT_EQ(file.labelmap.labels, f.volume.labels);
  EXPECT_EQ(file.labelmap.voxel_to_world, as_floats(ct_sform()));
  EXPECT_EQ(file.sform_code, NIFTI_XFORM_SCANNER_ANAT);
  EXPECT_EQ(file.qform_code, 0);
  EXPECT_EQ(file.form_disagreement_voxels, std::nullopt);
  const std::int64_t inside = std::count(f.volume.labels.begin(), f.volume.labels.end(), 3);
  EXPECT_GT(inside, 200);
  EXPECT_EQ(label_voxel_count(file.labelmap, 3), inside);
}

TEST(NiftiReader, NiftiTwoKeepsTheSformInDoubles) {
  const Fixture f = sform_ball(2);
  const LabelmapFile file = read_nifti(nifti(f));
  EXPECT_EQ(file.nifti_version, 2);
  EXPECT_EQ(file.labelmap.labels, f.volume.labels);
  EXPECT_EQ(file.labelmap.voxel_to_world, ct_sform());
}

TEST(NiftiReader, AQformOnlyFileUsesItsQuaternionSpacingAndQfac) {
  Fixture f;
  f.volume = ball(8, 7, 6, 2.5);
  f.datatype = DT_INT16;
  f.qform_code = NIFTI_XFORM_SCANNER_ANAT;
  // b = c = d = 1/2: a = 1/2, a 120-degree turn about (1, 1, 1) that maps
  // i -> y, j -> z, k -> x; qfac -1 mirrors k.
  f.qform.b = f.qform.c = f.qform.d = 0.5;
  f.qform.qfac = -1;
  f.qform.spacing = {0.75, 1.25, 2.0};
  f.qform.offset = {10.5, -20.25, 30.0};
  const LabelmapFile file = read_nifti(nifti(f));
  Eigen::Matrix4d expected;
  expected << 0, 0, -2.0, 10.5,  //
      0.75, 0, 0, -20.25,        //
      0, 1.25, 0, 30.0,          //
      0, 0, 0, 1;
  EXPECT_EQ(file.labelmap.voxel_to_world, expected);
  EXPECT_EQ(file.qform, expected);
  EXPECT_EQ(file.sform_code, 0);
  EXPECT_EQ(file.labelmap.labels, f.volume.labels);
}

TEST(NiftiReader, AGeneralQuaternionGivesTheRotationOfTheNiftiFormula) {
  Fixture f;
  f.volume = ball(5, 5, 5, 1.5);
  f.qform_code = NIFTI_XFORM_ALIGNED_ANAT;
  f.qform.b = 0.1;
  f.qform.c = -0.3;
  f.qform.d = 0.2;
  f.qform.qfac = -1;
  f.qform.spacing = {0.9, 1.1, 3.0};
  f.qform.offset = {-5, 6, -7};
  const LabelmapFile file = read_nifti(nifti(f));
  // nifti1.h: R from (a, b, c, d), a = sqrt(1 - b^2 - c^2 - d^2); columns
  // times the spacings, the third also times qfac.
  const double b = static_cast<float>(0.1), c = static_cast<float>(-0.3),
               d = static_cast<float>(0.2), a = std::sqrt(1 - b * b - c * c - d * d);
  Eigen::Matrix3d r;
  r << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),  //
      2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b),   //
      2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b;
  const Eigen::Matrix3d m = r * Eigen::Vector3d(0.9, 1.1, -3.0).asDiagonal();
  const Eigen::Matrix3d linear = file.labelmap.voxel_to_world.topLeftCorner<3, 3>();
  const Eigen::Vector3d offset = file.labelmap.voxel_to_world.topRightCorner<3, 1>();
  EXPECT_TRUE(linear.isApprox(m, 1e-6)) << linear;
  EXPECT_EQ(offset, Eigen::Vector3d(-5, 6, -7));
  EXPECT_LT(linear.determinant(), 0);
}

TEST(NiftiReader, GzipAndBigEndianCopiesReadTheSame) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    Fixture f = sform_ball(version);
    f.datatype = DT_INT32;
    const LabelmapFile plain = read_nifti(nifti(f));
    expect_same(read_nifti(gzip(nifti(f))), plain);
    const std::string big = nifti(f, true);
    EXPECT_EQ(big.substr(0, 4),
              version == 1 ? std::string("\0\0\x01\x5c", 4) : std::string("\0\0\x02\x1c", 4));
    expect_same(read_nifti(big), plain);
    expect_same(read_nifti(gzip(big)), plain);
  }
}

TEST(NiftiReader, EveryLabelDatatypeReadsTheSameLabels) {
  Fixture f = sform_ball(1);
  const std::vector<std::int32_t> expected = f.volume.labels;
  for (int datatype : {DT_UINT8, DT_INT8, DT_INT16, DT_UINT16, DT_INT32, DT_UINT32, DT_INT64,
                       DT_UINT64, DT_FLOAT32, DT_FLOAT64}) {
    SCOPED_TRACE(datatype);
    f.datatype = datatype;
    EXPECT_EQ(read_nifti(nifti(f)).labelmap.labels, expected);
    EXPECT_EQ(read_nifti(nifti(f, true)).labelmap.labels, expected);
  }
}

TEST(NiftiReader, ScalingIsAppliedToTheStoredValues) {
  Fixture f = sform_ball(1);
  f.scl_slope = 2;
  f.scl_inter = 1;
  const LabelmapFile file = read_nifti(nifti(f));
  EXPECT_EQ(label_voxel_count(file.labelmap, 7),
            std::count(f.volume.labels.begin(), f.volume.labels.end(), 3));
  EXPECT_EQ(label_voxel_count(file.labelmap, 1),
            std::count(f.volume.labels.begin(), f.volume.labels.end(), 0));
}

TEST(NiftiReader, TheFormDisagreementIsMeasuredInVoxels) {
  // The qform of the sform [[0 0 -2 ..] ...] above, and that sform shifted.
  Fixture f;
  f.volume = ball(8, 7, 6, 2.5);
  f.qform_code = NIFTI_XFORM_SCANNER_ANAT;
  f.qform.b = f.qform.c = f.qform.d = 0.5;
  f.qform.qfac = -1;
  f.qform.spacing = {0.75, 1.25, 2.0};
  f.qform.offset = {10.5, -20.25, 30.0};
  f.sform_code = NIFTI_XFORM_SCANNER_ANAT;
  f.sform << 0, 0, -2.0, 10.5, 0.75, 0, 0, -20.25, 0, 1.25, 0, 30.0, 0, 0, 0, 1;
  const LabelmapFile agree = read_nifti(nifti(f));
  ASSERT_TRUE(agree.form_disagreement_voxels.has_value());
  EXPECT_LT(*agree.form_disagreement_voxels, 0.5);
  EXPECT_EQ(*agree.form_disagreement_voxels, 0.0);

  f.sform(1, 3) += 2 * 0.75;  // two voxels along i (0.75 mm, the smallest spacing)
  const LabelmapFile disagree = read_nifti(nifti(f));
  ASSERT_TRUE(disagree.form_disagreement_voxels.has_value());
  EXPECT_GT(*disagree.form_disagreement_voxels, 0.5);
  EXPECT_NEAR(*disagree.form_disagreement_voxels, 2.0, 1e-6);
  EXPECT_EQ(disagree.labelmap.voxel_to_world, disagree.sform);  // the sform wins
  EXPECT_EQ(disagree.labelmap.voxel_to_world(1, 3), -20.25 + 1.5);
}

TEST(NiftiReader, AFourDimensionalFileWithOneVolumeIsAccepted) {
  Fixture f = sform_ball(1);
  f.dim4 = 1;
  EXPECT_EQ(read_nifti(nifti(f)).labelmap.labels, f.volume.labels);
}

TEST(NiftiReader, BadFilesAreRejectedWithTheReason) {
  EXPECT_EQ(error_of(""), "the file is empty");

  Fixture f = sform_ball(1);
  f.sform_code = 0;
  EXPECT_NE(error_of(nifti(f)).find("neither sform nor qform is set"), std::string::npos);

  const std::string whole = nifti(sform_ball(1));
  EXPECT_EQ(error_of(whole.substr(0, whole.size() - 1)),
            "the voxel data is truncated: 1287 bytes expected from byte 352, the file has 1638 "
            "bytes");
  EXPECT_NE(error_of(gzip(whole.substr(0, 1000))).find("the voxel data is truncated"),
            std::string::npos);
  const std::string packed = gzip(whole);
  EXPECT_EQ(error_of(packed.substr(0, packed.size() / 2)),
            "gzip: the compressed data is truncated");
  EXPECT_EQ(error_of(whole.substr(0, 200)), "truncated NIfTI-1 header: 200 of 348 bytes");
  EXPECT_NE(error_of(std::string(400, 'x')).find("not a NIfTI file"), std::string::npos);

  Fixture floats = sform_ball(2);
  floats.datatype = DT_FLOAT32;
  floats.values.assign(floats.volume.labels.begin(), floats.volume.labels.end());
  floats.values[17] = 2.5;
  EXPECT_EQ(error_of(nifti(floats)),
            "voxel 17 holds 2.5, not an integer: a labelmap holds integer labels");

  Fixture four = sform_ball(1);
  four.dim4 = 2;
  EXPECT_EQ(error_of(nifti(four)), "dim[4] is 2: a labelmap has one volume, this file has several");

  std::string rgb = nifti(sform_ball(1));
  const std::int16_t rgb24 = DT_RGB24;
  std::memcpy(&rgb[offsetof(nifti_1_header, datatype)], &rgb24, sizeof rgb24);
  EXPECT_EQ(error_of(rgb),
            "datatype 128 is not a label type (integers of 8 to 64 bits, float32, float64)");
}

}  // namespace
}  // namespace mirsplan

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

namespace mirsplan {
namespace {

struct Volume {
  std::array<std::int64_t, 3> dims{0, 0, 0};
  std::vector<std::int32_t> labels;
};

// Label 3 inside a ball, 0 elsewhere (i fastest).
Volume ball(std::int64_t nx, std::int64_t ny, std::int64_t nz, double radius) {
  Volume v;
  v.dims = {nx, ny, nz};
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const double r = std::hypot(i - 0.5 * (nx - 1), j - 0.5 * (ny - 1), k - 0.5 * (nz - 1));
        v.labels.push_back(r < radius ? 3 : 0);
      }
  return v;
}

// Scaled, rotated and translated: a CT's sform.
Eigen::Matrix4d ct_sform() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -1, 0.5).normalized()) *
                            Eigen::Vector3d(0.7, 0.8, 2.5).asDiagonal();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(-180.5, 90.25, -300.0);
  return m;
}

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
  std::vector<double> values;  // voxel values to store instead of the labels
};

template <class T>
void append(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

void append_voxel(std::string& out, int datatype, double v) {
  switch (datatype) {
    case DT_UINT8:
      append(out, static_cast<std::uint8_t>(v));
      break;
    case DT_INT8:
      append(out, static_cast<std::int8_t>(v));
      break;
    case DT_INT16:
      append(out, static_cast<std::int16_t>(v));
      break;
    case DT_UINT16:
      append(out, static_cast<std::uint16_t>(v));
      break;
    case DT_INT32:
      append(out, static_cast<std::int32_t>(v));
      break;
    case DT_UINT32:
      append(out, static_cast<std::uint32_t>(v));
      break;
    case DT_INT64:
      append(out, static_cast<std::int64_t>(v));
      break;
    case DT_UINT64:
      append(out, static_cast<std::uint64_t>(v));
      break;
    case DT_FLOAT32:
      append(out, static_cast<float>(v));
      break;
    case DT_FLOAT64:
      append(out, v);
      break;
    default:
      ADD_FAILURE() << "datatype " << datatype;
  }
}

int bytes_of(int datatype) {
  std::string probe;
  append_voxel(probe, datatype, 0);
  return static_cast<int>(probe.size());
}

// Fills the fields both header versions share (H: nifti_1_header or nifti_2_header).
template <class H>
void fill(H& h, const Fixture& f) {
  const Volume& v = f.volume;
  h.dim[0] = f.dim4 > 0 ? 4 : 3;
  for (int a = 0; a < 3; ++a) h.dim[a + 1] = v.dims[a];
  h.dim[4] = f.dim4 > 0 ? f.dim4 : 1;
  for (int a = 5; a < 8; ++a) h.dim[a] = 1;
  h.datatype = static_cast<decltype(h.datatype)>(f.datatype);
  h.bitpix = static_cast<decltype(h.bitpix)>(8 * bytes_of(f.datatype));
  h.pixdim[0] = f.qform.qfac;
  for (int a = 0; a < 3; ++a) h.pixdim[a + 1] = f.qform.spacing[a];
  h.scl_slope = f.scl_slope;
  h.scl_inter = f.scl_inter;
  h.qform_code = f.qform_code;
  h.sform_code = f.sform_code;
  h.quatern_b = f.qform.b;
  h.quatern_c = f.qform.c;
  h.quatern_d = f.qform.d;
  h.qoffset_x = f.qform.offset.x();
  h.qoffset_y = f.qform.offset.y();
  h.qoffset_z = f.qform.offset.z();
  for (int c = 0; c < 4; ++c) {
    h.srow_x[c] = f.sform(0, c);
    h.srow_y[c] = f.sform(1, c);
    h.srow_z[c] = f.sform(2, c);
  }
}

template <class T>
void flip(T& field) {
  char raw[sizeof(T)];
  std::memcpy(raw, &field, sizeof(T));
  std::reverse(raw, raw + sizeof(T));
  std::memcpy(&field, raw, sizeof(T));
}
template <class T, std::size_t N>
void flip(T (&fields)[N]) {
  for (T& f : fields) flip(f);
}

// Every field fill() sets, byte-swapped: the big-endian file of a
// little-endian machine (the rest of the header is zeros).
template <class H>
void flip_header(H& h) {
  flip(h.sizeof_hdr);
  flip(h.dim);
  flip(h.datatype);
  flip(h.bitpix);
  flip(h.pixdim);
  flip(h.vox_offset);
  flip(h.scl_slope);
  flip(h.scl_inter);
  flip(h.qform_code);
  flip(h.sform_code);
  flip(h.quatern_b);
  flip(h.quatern_c);
  flip(h.quatern_d);
  flip(h.qoffset_x);
  flip(h.qoffset_y);
  flip(h.qoffset_z);
  flip(h.srow_x);
  flip(h.srow_y);
  flip(h.srow_z);
}

std::string nifti(const Fixture& f, bool big_endian = false) {
  std::string out;
  if (f.version == 1) {
    nifti_1_header h{};
    h.sizeof_hdr = 348;
    h.vox_offset = 352;
    std::memcpy(h.magic, "n+1", 4);
    fill(h, f);
    if (big_endian) flip_header(h);
    out.append(reinterpret_cast<const char*>(&h), sizeof h);
  } else {
    nifti_2_header h{};
    h.sizeof_hdr = 540;
    h.vox_offset = 544;
    std::memcpy(h.magic, "n+2\0\r\n\032\n", 8);
    fill(h, f);
    if (big_endian) flip_header(h);
    out.append(reinterpret_cast<const char*>(&h), sizeof h);
  }
  out.append(4, '\0');  // no extensions
  const std::size_t count = f.values.empty() ? f.volume.labels.size() : f.values.size();
  for (std::size_t i = 0; i < count; ++i) {
    std::string voxel;
    append_voxel(voxel, f.datatype, f.values.empty() ? f.volume.labels[i] : f.values[i]);
    if (big_endian) std::reverse(voxel.begin(), voxel.end());
    out += voxel;
  }
  return out;
}

std::string gzip(const std::string& bytes) {
  z_stream s{};
  EXPECT_EQ(deflateInit2(&s, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&s, bytes.size()), '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  s.avail_in = static_cast<uInt>(bytes.size());
  s.next_out = reinterpret_cast<Bytef*>(&out[0]);
  s.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&s, Z_FINISH), Z_STREAM_END);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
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

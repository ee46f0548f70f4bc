// read_nifti: the header through nifticlib (byte order, qform from the
// quaternion), the voxels read here straight from the bytes in memory
// (nifticlib's own readers want a file name).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include <Eigen/LU>
#include <nifti2_io.h>

#include <mirsplan/anatomy_files.h>

#include "import/gzip.h"
#include "import/nifti_voxels.h"

namespace mirsplan {
namespace {

// A 512 x 512 x 1000 int32 labelmap is 1 GiB; twice that is no CT.
constexpr std::size_t kMaxInflatedBytes = std::size_t{2} << 30;
constexpr std::int64_t kMaxVoxels = std::int64_t{1} << 30;

static_assert(sizeof(nifti_1_header) == 348 && sizeof(nifti_2_header) == 540,
              "nifticlib's header structs are the on-disk layout");

// The header fields checked here, before nifticlib sees the header: its
// converters print to stderr (whatever the debug level) on the faults these
// checks catch first.
struct RawHeader {
  int version = 1;
  bool swap = false;
  std::int64_t dim[8] = {};
  int datatype = 0;
  double vox_offset = 0.0;
};

std::int32_t int32_at(const std::string& bytes) {
  std::int32_t v;
  std::memcpy(&v, bytes.data(), sizeof v);
  return v;
}

std::int32_t swapped(std::int32_t v) {
  nifti_swap_4bytes(1, &v);
  return v;
}

void check_magic(const char* magic, int version) {
  const char single[4] = {'n', '+', static_cast<char>('0' + version), '\0'};
  const char pair[4] = {'n', 'i', static_cast<char>('0' + version), '\0'};
  if (std::memcmp(magic, single, 4) == 0) return;
  if (std::memcmp(magic, pair, 4) == 0) {
    throw AnatomyFileError("a NIfTI header of a .hdr/.img pair (magic \"ni" +
                           std::to_string(version) +
                           "\"): only single-file NIfTI (.nii, .nii.gz) carries its voxels");
  }
  throw AnatomyFileError("not a NIfTI-" + std::to_string(version) + " file: magic is not \"n+" +
                         std::to_string(version) +
                         "\" (an Analyze 7.5 header has no patient orientation)");
}

void check_header(const RawHeader& h) {
  const std::int64_t rank = h.dim[0];
  if (rank < 3 || rank > 7) {
    throw AnatomyFileError("dim[0] is " + std::to_string(rank) + ": a labelmap is a 3-D volume");
  }
  for (int axis = 1; axis <= 3; ++axis) {
    if (h.dim[axis] < 1) {
      throw AnatomyFileError("dim[" + std::to_string(axis) + "] is " + std::to_string(h.dim[axis]) +
                             ": no voxels along that axis");
    }
  }
  for (int axis = 4; axis <= rank; ++axis) {
    if (h.dim[axis] != 1) {
      throw AnatomyFileError("dim[" + std::to_string(axis) + "] is " + std::to_string(h.dim[axis]) +
                             ": a labelmap has one volume, this file has several");
    }
  }
  std::int64_t voxels = 1;
  for (int axis = 1; axis <= 3; ++axis) {
    if (h.dim[axis] > kMaxVoxels / voxels) {
      throw AnatomyFileError("the volume has more than " + std::to_string(kMaxVoxels) +
                             " voxels (" + std::to_string(h.dim[1]) + " x " +
                             std::to_string(h.dim[2]) + " x " + std::to_string(h.dim[3]) + ")");
    }
    voxels *= h.dim[axis];
  }
  if (!nifti_label_datatype(h.datatype)) {
    throw AnatomyFileError("datatype " + std::to_string(h.datatype) +
                           " is not a label type (integers of 8 to 64 bits, float32, float64)");
  }
  // NIfTI-1 stores it as a float that nifticlib casts to int.
  const double max_offset = h.version == 1 ? 2147483647.0 : 9e18;
  if (!std::isfinite(h.vox_offset) || h.vox_offset < 0 || h.vox_offset > max_offset) {
    throw AnatomyFileError("vox_offset is not a byte offset");
  }
}

struct FreeImage {
  void operator()(nifti_image* image) const { nifti_image_free(image); }
};
using Image = std::unique_ptr<nifti_image, FreeImage>;

// Parses the header at the start of `bytes` into nifticlib's image struct (no
// data); `raw` gets the fields needed to find and decode the voxels.
Image read_header(const std::string& bytes, RawHeader& raw) {
  if (bytes.size() < 4) throw AnatomyFileError("too short for a NIfTI header");
  const std::int32_t size = int32_at(bytes);
  raw.version = size == 348 || swapped(size) == 348   ? 1
                : size == 540 || swapped(size) == 540 ? 2
                                                      : 0;
  if (raw.version == 0) {
    throw AnatomyFileError("not a NIfTI file: sizeof_hdr is " + std::to_string(size) +
                           " (348 for NIfTI-1, 540 for NIfTI-2)");
  }
  raw.swap = size != 348 && size != 540;
  const std::size_t header_bytes = raw.version == 1 ? 348 : 540;
  if (bytes.size() < header_bytes) {
    throw AnatomyFileError("truncated NIfTI-" + std::to_string(raw.version) +
                           " header: " + std::to_string(bytes.size()) + " of " +
                           std::to_string(header_bytes) + " bytes");
  }
  // Swapped here, so that nifticlib sees native order and checks nothing twice.
  nifti_image* image = nullptr;
  if (raw.version == 1) {
    nifti_1_header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    if (raw.swap) nifti_swap_as_nifti1(&h);
    check_magic(h.magic, 1);
    for (int i = 0; i < 8; ++i) raw.dim[i] = h.dim[i];
    raw.datatype = h.datatype;
    raw.vox_offset = h.vox_offset;
    check_header(raw);
    image = nifti_convert_n1hdr2nim(h, nullptr);
  } else {
    nifti_2_header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    if (raw.swap) nifti_swap_as_nifti2(&h);
    check_magic(h.magic, 2);
    for (int i = 0; i < 8; ++i) raw.dim[i] = h.dim[i];
    raw.datatype = h.datatype;
    raw.vox_offset = static_cast<double>(h.vox_offset);
    check_header(raw);
    image = nifti_convert_n2hdr2nim(h, nullptr);
  }
  if (image == nullptr) throw AnatomyFileError("nifticlib rejected the header");
  return Image(image);
}

Eigen::Matrix4d matrix(const nifti_dmat44& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m.m[r][c];
  }
  return out;
}

void check_form(const Eigen::Matrix4d& form, const char* name) {
  if (!form.allFinite()) {
    throw AnatomyFileError(std::string("the ") + name + " is not finite");
  }
  if (form.topLeftCorner<3, 3>().determinant() == 0.0) {
    throw AnatomyFileError(std::string("the ") + name + " is singular (a zero-volume voxel)");
  }
}

// The largest distance between where the two forms put a corner voxel, in
// units of the smallest voxel spacing `used` gives.
double disagreement_voxels(const Eigen::Matrix4d& used, const Eigen::Matrix4d& other,
                           const std::array<std::int64_t, 3>& dims) {
  double largest = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector4d index(1.0, 1.0, 1.0, 1.0);
    for (int axis = 0; axis < 3; ++axis) {
      index[axis] = (corner >> axis & 1) != 0 ? static_cast<double>(dims[axis] - 1) : 0.0;
    }
    largest = std::max(largest, (used * index - other * index).head<3>().norm());
  }
  const double spacing = used.topLeftCorner<3, 3>().colwise().norm().minCoeff();
  return largest / spacing;
}

}  // namespace

LabelmapFile read_nifti(const std::string& file_bytes) {
  if (file_bytes.empty()) throw AnatomyFileError("the file is empty");
  static std::once_flag quiet;
  std::call_once(quiet, [] { nifti_set_debug_level(0); });

  std::string inflated;
  if (is_gzip(file_bytes)) inflated = gunzip(file_bytes, kMaxInflatedBytes);
  const std::string& bytes = is_gzip(file_bytes) ? inflated : file_bytes;

  RawHeader raw;
  const Image image = read_header(bytes, raw);

  LabelmapFile file;
  file.nifti_version = raw.version;
  Labelmap& map = file.labelmap;
  map.dims = {raw.dim[1], raw.dim[2], raw.dim[3]};
  file.sform_code = image->sform_code;
  file.qform_code = image->qform_code;
  if (file.sform_code > 0) file.sform = matrix(image->sto_xyz);
  if (file.qform_code > 0) file.qform = matrix(image->qto_xyz);
  if (file.sform_code > 0) {
    check_form(file.sform, "sform");
    map.voxel_to_world = file.sform;
  } else if (file.qform_code > 0) {
    check_form(file.qform, "qform");
    map.voxel_to_world = file.qform;
  } else {
    throw AnatomyFileError(
        "neither sform nor qform is set (sform_code and qform_code are 0): the voxels have no "
        "position in patient coordinates");
  }
  // The forms are in the header's spatial unit (NIfTI: unknown means mm).
  const int units = XYZT_TO_SPACE(image->xyz_units);
  file.millimetres_per_unit = units == NIFTI_UNITS_METER    ? 1000.0
                              : units == NIFTI_UNITS_MICRON ? 1e-3
                                                            : 1.0;
  map.voxel_to_world.topRows<3>() *= file.millimetres_per_unit;
  if (file.sform_code > 0 && file.qform_code > 0 && file.qform.allFinite()) {
    file.form_disagreement_voxels = disagreement_voxels(file.sform, file.qform, map.dims);
  }

  // nifticlib puts the data no earlier than the header's end, as the format says.
  const auto offset = static_cast<std::uint64_t>(image->iname_offset);
  const std::int64_t count = map.dims[0] * map.dims[1] * map.dims[2];
  const std::uint64_t data_bytes = static_cast<std::uint64_t>(count) *
                                   static_cast<std::uint64_t>(nifti_voxel_bytes(raw.datatype));
  if (offset > bytes.size() || data_bytes > bytes.size() - offset) {
    throw AnatomyFileError("the voxel data is truncated: " + std::to_string(data_bytes) +
                           " bytes expected from byte " + std::to_string(offset) +
                           ", the file has " + std::to_string(bytes.size()) +
                           (is_gzip(file_bytes) ? " bytes decompressed" : " bytes"));
  }
  map.labels = nifti_labels(bytes.data() + offset, count, raw.datatype, raw.swap,
                            {image->scl_slope, image->scl_inter});
  return file;
}

}  // namespace mirsplan

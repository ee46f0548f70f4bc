#include "import/nifti_voxels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

#include <nifti1.h>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {
namespace {

template <class T>
T load(const char* p, bool swap) {
  char raw[sizeof(T)];
  std::memcpy(raw, p, sizeof(T));
  if (swap) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

[[noreturn]] void bad_value(std::int64_t voxel, double value, const char* why) {
  std::ostringstream text;
  text.precision(17);
  text << "voxel " << voxel << " holds " << value << ", " << why
       << ": a labelmap holds integer labels";
  throw AnatomyFileError(text.str());
}

template <class T>
void convert(const char* data, std::int64_t count, bool swap, VoxelScaling scaling,
             std::vector<std::int32_t>& labels) {
  constexpr auto lo = std::numeric_limits<std::int32_t>::min();
  constexpr auto hi = std::numeric_limits<std::int32_t>::max();
  const bool scaled = scaling.slope != 0.0 && !(scaling.slope == 1.0 && scaling.inter == 0.0);
  for (std::int64_t v = 0; v < count; ++v) {
    const T stored = load<T>(data + v * static_cast<std::int64_t>(sizeof(T)), swap);
    if constexpr (std::is_integral_v<T>) {
      if (!scaled) {
        if (static_cast<long double>(stored) < lo || static_cast<long double>(stored) > hi) {
          bad_value(v, static_cast<double>(stored), "which does not fit in 32 bits");
        }
        labels[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(stored);
        continue;
      }
    }
    double value = static_cast<double>(stored);
    if (scaled) value = scaling.slope * value + scaling.inter;
    if (!std::isfinite(value) || value != std::floor(value)) {
      bad_value(v, value, "not an integer");
    }
    if (value < lo || value > hi) bad_value(v, value, "which does not fit in 32 bits");
    labels[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(value);
  }
}

}  // namespace

int nifti_voxel_bytes(int datatype) {
  switch (datatype) {
    case DT_UINT8:
    case DT_INT8:
      return 1;
    case DT_INT16:
    case DT_UINT16:
      return 2;
    case DT_INT32:
    case DT_UINT32:
    case DT_FLOAT32:
      return 4;
    case DT_INT64:
    case DT_UINT64:
    case DT_FLOAT64:
      return 8;
    default:
      return 0;
  }
}

bool nifti_label_datatype(int datatype) { return nifti_voxel_bytes(datatype) > 0; }

std::vector<std::int32_t> nifti_labels(const char* data, std::int64_t count, int datatype,
                                       bool swap, VoxelScaling scaling) {
  std::vector<std::int32_t> labels(static_cast<std::size_t>(count));
  switch (datatype) {
    case DT_UINT8:
      convert<std::uint8_t>(data, count, swap, scaling, labels);
      break;
    case DT_INT8:
      convert<std::int8_t>(data, count, swap, scaling, labels);
      break;
    case DT_INT16:
      convert<std::int16_t>(data, count, swap, scaling, labels);
      break;
    case DT_UINT16:
      convert<std::uint16_t>(data, count, swap, scaling, labels);
      break;
    case DT_INT32:
      convert<std::int32_t>(data, count, swap, scaling, labels);
      break;
    case DT_UINT32:
      convert<std::uint32_t>(data, count, swap, scaling, labels);
      break;
    case DT_INT64:
      convert<std::int64_t>(data, count, swap, scaling, labels);
      break;
    case DT_UINT64:
      convert<std::uint64_t>(data, count, swap, scaling, labels);
      break;
    case DT_FLOAT32:
      convert<float>(data, count, swap, scaling, labels);
      break;
    case DT_FLOAT64:
      convert<double>(data, count, swap, scaling, labels);
      break;
    default:
      throw AnatomyFileError("NIfTI datatype " + std::to_string(datatype) +
                             " is not a label type (integers of 8 to 64 bits, float32, float64)");
  }
  return labels;
}

}  // namespace mirsplan

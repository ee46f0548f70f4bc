#include "tests/support/nifti_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <nifti2.h>
#include <zlib.h>

namespace mirsplan::testing_support {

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

namespace {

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
  h.xyzt_units = static_cast<decltype(h.xyzt_units)>(f.xyzt_units);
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
  flip(h.xyzt_units);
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

}  // namespace

std::string nifti(const Fixture& f, bool big_endian) {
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

}  // namespace mirsplan::testing_support

#include "import/gzip.h"

#include <algorithm>
#include <climits>

#include <zlib.h>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gunzip(const std::string& bytes, std::size_t max_bytes) {
  z_stream stream{};
  // 16 + MAX_WBITS: a gzip wrapper, not a raw or zlib stream.
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK) {
    throw AnatomyFileError("gzip: zlib could not start");
  }
  struct End {
    z_stream* s;
    ~End() { inflateEnd(s); }
  } end{&stream};

  std::string out;
  std::size_t in_at = 0;
  int status = Z_OK;
  while (true) {
    if (stream.avail_in == 0 && in_at < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(bytes.size() - in_at, UINT_MAX);
      stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + in_at));
      stream.avail_in = static_cast<uInt>(n);
      in_at += n;
    }
    if (out.size() >= max_bytes) {
      throw AnatomyFileError("gzip: the file inflates to more than " + std::to_string(max_bytes) +
                             " bytes");
    }
    const std::size_t room = std::min<std::size_t>(
        {std::max<std::size_t>(out.size(), 1 << 16), max_bytes - out.size(), std::size_t{1} << 30});
    const std::size_t before = out.size();
    out.resize(before + room);
    stream.next_out = reinterpret_cast<Bytef*>(&out[before]);
    stream.avail_out = static_cast<uInt>(room);
    status = inflate(&stream, Z_NO_FLUSH);
    out.resize(before + room - stream.avail_out);
    if (status == Z_STREAM_END) {
      // Concatenated members are one stream (gzip's own rule); trailing
      // zero padding, as some writers add, is not a member.
      const std::size_t left = stream.avail_in + (bytes.size() - in_at);
      const std::size_t rest_at = bytes.size() - left;
      if (left == 0 || bytes.find_first_not_of('\0', rest_at) == std::string::npos) break;
      if (inflateReset(&stream) != Z_OK) throw AnatomyFileError("gzip: zlib could not restart");
      continue;
    }
    if (status == Z_BUF_ERROR && stream.avail_in == 0 && in_at == bytes.size()) {
      throw AnatomyFileError("gzip: the compressed data is truncated");
    }
    if (status != Z_OK && status != Z_BUF_ERROR) {
      throw AnatomyFileError(std::string("gzip: corrupt compressed data (") +
                             (stream.msg != nullptr ? stream.msg : "zlib error") + ")");
    }
  }
  return out;
}

}  // namespace mirsplan

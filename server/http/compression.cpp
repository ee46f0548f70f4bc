#include "server/http/compression.h"

#include <cstdlib>
#include <stdexcept>

#include <zlib.h>

#include "server/http/header_text.h"

namespace mirsplan::server {

bool accepts_gzip(std::string_view header) {
  bool gzip_listed = false, gzip_ok = false, any_ok = false;
  for (const std::string& piece : comma_list(header)) {
    const std::string item = squeezed_lower(piece);
    const std::size_t semi = item.find(';');
    const std::string coding = item.substr(0, semi);
    double q = 1.0;
    if (semi != std::string::npos && item.compare(semi + 1, 2, "q=") == 0)
      q = std::strtod(item.c_str() + semi + 3, nullptr);
    if (coding == "gzip" || coding == "x-gzip") {
      gzip_listed = true;
      gzip_ok = q > 0;
    } else if (coding == "*") {
      any_ok = q > 0;
    }
  }
  return gzip_listed ? gzip_ok : any_ok;
}

std::string gzip(std::string_view data, int level) {
  z_stream z{};
  // windowBits 15 + 16: a gzip header and trailer instead of zlib's.
  if (deflateInit2(&z, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(data.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw std::runtime_error("deflate did not finish");
  return out;
}

}  // namespace mirsplan::server

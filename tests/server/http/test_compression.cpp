// Accept-Encoding and the gzip stream the server answers with (RFC 1952).
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "server/http/compression.h"

namespace mirsplan::server {
namespace {

TEST(Compression, AcceptEncodingAndGzipStream) {
  for (const char* yes : {"gzip", "GZIP", "deflate, gzip;q=0.5", "br, *", "x-gzip", " gzip ; q=1 "})
    EXPECT_TRUE(accepts_gzip(yes)) << yes;
  for (const char* no : {"", "br", "identity", "gzip;q=0", "*;q=0", "*, gzip;q=0", "deflate"})
    EXPECT_FALSE(accepts_gzip(no)) << no;
  const std::string text(5000, 'a');
  const std::string packed = gzip(text, 1);
  ASSERT_GE(packed.size(), 18u);
  EXPECT_EQ(static_cast<unsigned char>(packed[0]), 0x1f);  // RFC 1952 magic
  EXPECT_EQ(static_cast<unsigned char>(packed[1]), 0x8b);
  EXPECT_LT(packed.size(), 100u);
  // The trailer: CRC-32 and the length mod 2^32, little-endian.
  const auto le32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(packed[at + k]);
    return v;
  };
  EXPECT_EQ(le32(packed.size() - 4), 5000u);
  EXPECT_EQ(le32(packed.size() - 8), crc32(0L, reinterpret_cast<const Bytef*>(text.data()), 5000));
}

}  // namespace
}  // namespace mirsplan::server

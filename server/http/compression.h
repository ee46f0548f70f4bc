// Response compression, done here rather than by httplib: cpp-httplib 0.11
// compresses every answer whose client accepts "br" with brotli at its
// slowest quality (measured: 1.4 s for the UI's 680 kB script, 3.5 s for a
// 1.4 MB scene geometry) and has no switch to turn that off. The server
// takes Accept-Encoding away from httplib before routing (http_server.cpp)
// and gzips large answers itself.
#pragma once

#include <string>
#include <string_view>

namespace mirsplan::server {

// Whether an Accept-Encoding value accepts gzip: "gzip" or "*" with a
// q-value above 0 (RFC 9110 12.5.3).
bool accepts_gzip(std::string_view accept_encoding);

// The gzip stream (RFC 1952) of `data`; level 1 (fast) to 9 (small).
std::string gzip(std::string_view data, int level);

// Answers smaller than this go out as they are: the header costs more than it saves.
constexpr std::size_t kCompressMinBytes = 1024;

}  // namespace mirsplan::server

// A PNG file from 8-bit RGB pixels (zlib's deflate and CRC), for the pictures
// the benchmarks write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mirsplan::cli {

// `rgb` holds width * height * 3 bytes, row by row from the top.
std::string png_rgb(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace mirsplan::cli

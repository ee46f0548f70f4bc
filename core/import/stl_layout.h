// The binary STL layout (an 80-byte header, a uint32 triangle count, 50 bytes
// a triangle), which tells a binary STL from an ASCII one and a truncated
// binary STL from a whole one before stl_reader.h parses it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace mirsplan {

constexpr std::size_t kStlHeaderBytes = 80;
constexpr std::size_t kStlTriangleBytes = 50;

// The triangle count a binary STL announces (little-endian at byte 80).
inline std::uint64_t stl_announced_triangles(const std::string& bytes) {
  if (bytes.size() < kStlHeaderBytes + 4) return 0;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + kStlHeaderBytes);
  return std::uint64_t{p[0]} | std::uint64_t{p[1]} << 8 | std::uint64_t{p[2]} << 16 |
         std::uint64_t{p[3]} << 24;
}

// Binary exactly when the size matches the announced count (as Assimp decided
// it too): a binary header may itself begin with "solid".
inline bool stl_is_binary(const std::string& bytes) {
  return bytes.size() >= kStlHeaderBytes + 4 &&
         bytes.size() == kStlHeaderBytes + 4 + kStlTriangleBytes * stl_announced_triangles(bytes);
}

}  // namespace mirsplan

// Triangles as their corners' positions, in file order: what the STL and OBJ
// readers give read_mesh, which joins identical corners into vertices.
#pragma once

#include <array>
#include <charconv>
#include <cstddef>
#include <string_view>
#include <vector>

namespace mirsplan {

using Corner = std::array<float, 3>;  // single precision, as the formats store it
using TriangleSoup = std::vector<std::array<Corner, 3>>;

// One decimal number in C notation (an optional sign, digits, a fraction, an
// exponent; also inf and nan, which read_mesh refuses), correctly rounded to
// float whatever the locale. False unless all of `text` is the number.
inline bool parse_float(std::string_view text, float* out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars takes no '+'
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace mirsplan

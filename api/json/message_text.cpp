#include "json/message_text.h"

#include <cstdio>

namespace mirsplan::api {

std::string format_number(double value) {
  // Ten significant digits: exact for the millimetre values people type,
  // without the noise of a full round-trip representation.
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string format_vec3(const Vec3& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) +
         ")";
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += ", ";
    text += '"' + name + '"';
  }
  return text;
}

const char* axis_name(int axis) {
  static const char* const kNames[] = {"x", "y", "z"};
  return kNames[axis];
}

}  // namespace mirsplan::api

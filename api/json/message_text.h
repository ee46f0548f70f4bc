// Numbers, points and name lists as they appear inside error messages.
#pragma once

#include <string>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan::api {

std::string format_number(double value);                         // "2.5", "1e+06"
std::string format_vec3(const Vec3& p);                          // "(1, 2.5, -3)"
std::string quoted_list(const std::vector<std::string>& names);  // "\"a\", \"b\""
const char* axis_name(int axis);                                 // "x", "y", "z"

}  // namespace mirsplan::api

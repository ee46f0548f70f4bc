// Small text helpers for header values, list flags and token-file lines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mirsplan::server {

// The pieces between commas, as they are: "a, b," gives "a", " b", "".
std::vector<std::string> comma_list(std::string_view text);
// Without leading and trailing spaces, tabs and line ends.
std::string trimmed(std::string_view text);
// Lower case with every blank removed: "Gzip ; Q=0" gives "gzip;q=0".
std::string squeezed_lower(std::string_view text);

}  // namespace mirsplan::server

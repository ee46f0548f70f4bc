// Building JSON pointers (RFC 6901) for error messages while walking a document.
#pragma once

#include <cstddef>
#include <string>

namespace mirsplan::api {

// `parent` + "/" + key, with "~" and "/" in the key escaped as "~0" and "~1".
std::string child_pointer(const std::string& parent, const std::string& key);
// `parent` + "/" + index.
std::string child_pointer(const std::string& parent, std::size_t index);

}  // namespace mirsplan::api

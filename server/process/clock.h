// Wall-clock times as the API writes them: RFC 3339, UTC, milliseconds.
#pragma once

#include <string>

namespace mirsplan::server {

std::string now_rfc3339();

}  // namespace mirsplan::server

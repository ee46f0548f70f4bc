// Random, unguessable identifiers: 128 bits from the operating system's
// generator, as lowercase hex behind a type prefix ("sc_", "pl_").
#pragma once

#include <string>

namespace mirsplan::server {

std::string random_id(const std::string& prefix);

}  // namespace mirsplan::server

// A job's status and kind as both stores spell them in their rows (the api's
// names), read back: an unknown status is a damaged row, named with its backend.
#pragma once

#include <string>

#include <mirsplan/api/resources.h>

namespace mirsplan::server {

api::PlanState stored_state(const std::string& name, const char* backend);
api::JobKind stored_kind(const std::string& name);  // anything but "port_search" is a plan

}  // namespace mirsplan::server

#include "server/store/stored_names.h"

#include <stdexcept>

namespace mirsplan::server {

api::PlanState stored_state(const std::string& name, const char* backend) {
  if (const auto state = api::parse_plan_state(name)) return *state;
  throw std::runtime_error(std::string(backend) + ": a job row has an unknown status '" + name +
                           "'");
}

api::JobKind stored_kind(const std::string& name) {
  return name == api::job_kind_name(api::JobKind::port_search) ? api::JobKind::port_search
                                                               : api::JobKind::plan;
}

}  // namespace mirsplan::server

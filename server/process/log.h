// The service's log lines (spdlog): one per request and one per job state
// change, as text or as JSON objects (--log-format json) for machines.
#pragma once

#include <string>

namespace mirsplan::server {

void configure_logging(const std::string& format);  // "text" | "json"
// `token_id`: auth.h's token_id() of the caller's token; empty without one.
void log_request(const std::string& request_id, const std::string& method, const std::string& path,
                 int status, std::size_t bytes, double ms, const std::string& token_id);
void log_job(const std::string& plan_id, const std::string& status, const std::string& detail);
void log_info(const std::string& message);
void log_error(const std::string& message);

}  // namespace mirsplan::server

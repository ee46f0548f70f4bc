#include "server/process/log.h"

#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace mirsplan::server {
namespace {

bool g_json = false;

void emit(spdlog::level::level_enum level, const nlohmann::json& fields, const std::string& text) {
  if (g_json) {
    nlohmann::json line = fields;
    line["level"] = spdlog::level::to_string_view(level).data();
    spdlog::log(level, "{}", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  } else {
    spdlog::log(level, "{}", text);
  }
}

}  // namespace

void configure_logging(const std::string& format) {
  g_json = format == "json";
  // Logs go to stderr; stdout carries only the "listening on" line.
  auto logger = spdlog::stderr_logger_mt("mirsplan");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern(g_json ? "{\"time\":\"%Y-%m-%dT%H:%M:%S.%eZ\",\"log\":%v}"
                             : "[%Y-%m-%dT%H:%M:%S.%eZ] [%l] %v",
                      spdlog::pattern_time_type::utc);
  spdlog::flush_on(spdlog::level::info);
}

void log_request(const std::string& request_id, const std::string& method, const std::string& path,
                 int status, std::size_t bytes, double ms, const std::string& token_id) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f ms", ms);
  emit(spdlog::level::info,
       {{"event", "request"},
        {"request_id", request_id},
        {"method", method},
        {"path", path},
        {"status", status},
        {"bytes", bytes},
        {"ms", ms},
        {"token", token_id.empty() ? nlohmann::json(nullptr) : nlohmann::json(token_id)}},
       "request " + request_id + " " + method + " " + path + " " + std::to_string(status) + " " +
           std::to_string(bytes) + " B " + text + (token_id.empty() ? "" : " " + token_id));
}

void log_job(const std::string& plan_id, const std::string& status, const std::string& detail) {
  emit(spdlog::level::info,
       {{"event", "job"}, {"plan_id", plan_id}, {"status", status}, {"detail", detail}},
       "job " + plan_id + " " + status + (detail.empty() ? "" : " (" + detail + ")"));
}

void log_info(const std::string& message) {
  emit(spdlog::level::info, {{"event", "info"}, {"message", message}}, message);
}

void log_error(const std::string& message) {
  emit(spdlog::level::err, {{"event", "error"}, {"message", message}}, message);
}

}  // namespace mirsplan::server

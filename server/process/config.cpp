#include "server/process/config.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <regex>

#include <mirsplan/thread_pool.h>

#include "server/http/header_text.h"

namespace mirsplan::server {
namespace {

using Setter = std::function<bool(ServerConfig&, const std::string&)>;

struct Flag {
  const char* name;
  const char* env;
  const char* help;
  Setter set;
  bool boolean = false;  // given alone; its variable is 1, true, 0 or false
};

bool to_bool(const std::string& s, bool* out) {
  if (s == "1" || s == "true") return *out = true, true;
  if (s == "0" || s == "false") return *out = false, true;
  return false;
}

// scheme://host[:port] with no path, as a browser sends it in Origin; or "*".
bool valid_origin(const std::string& s) {
  static const std::regex origin(
      R"(\*|https?://[A-Za-z0-9.-]+(:[0-9]{1,5})?|https?://\[[0-9A-Fa-f:.]+\](:[0-9]{1,5})?)");
  return std::regex_match(s, origin);
}

// A comma-separated list of origins, appended (the flag may be repeated).
bool add_origins(ServerConfig& c, const std::string& list) {
  for (const std::string& origin : comma_list(list)) {
    if (!valid_origin(origin)) return false;
    c.cors_origins.push_back(origin);
  }
  return true;
}

bool to_long(const std::string& s, long min, long max, long* out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < min || v > max) return false;
  *out = v;
  return true;
}

bool to_double(const std::string& s, double min, double max, double* out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(v >= min && v <= max)) return false;
  *out = v;
  return true;
}

// Setters for the common kinds of value: an integer or a number in a range,
// a text that must not be empty.
template <typename T>
Setter integer(T ServerConfig::*field, long min, long max) {
  return [=](ServerConfig& c, const std::string& v) {
    long n;
    return to_long(v, min, max, &n) && (c.*field = static_cast<T>(n), true);
  };
}

Setter number(double ServerConfig::*field, double min, double max) {
  return [=](ServerConfig& c, const std::string& v) { return to_double(v, min, max, &(c.*field)); };
}

Setter text(std::string ServerConfig::*field) {
  return [=](ServerConfig& c, const std::string& v) { return !v.empty() && (c.*field = v, true); };
}

bool set_database(ServerConfig& c, const std::string& v) {
  const bool url = v.rfind("postgresql://", 0) == 0 || v.rfind("postgres://", 0) == 0;
  return (v.empty() || url) && (c.database = v, true);
}

bool set_replica_name(ServerConfig& c, const std::string& v) {
  return !v.empty() && v.size() <= 200 && (c.replica_name = v, true);
}

bool set_log_format(ServerConfig& c, const std::string& v) {
  return (v == "text" || v == "json") && (c.log_format = v, true);
}

// In the order --help lists them.
const std::vector<Flag>& flags() {
  using C = ServerConfig;
  static const std::vector<Flag> table = {
      {"host", "MIRSPLAN_HOST",
       "address to listen on (default 127.0.0.1; 0.0.0.0 in the container)", text(&C::host)},
      {"port", "MIRSPLAN_PORT", "TCP port (default 8080; 0 picks a free one)",
       integer(&C::port, 0, 65535)},
      {"workers", "MIRSPLAN_WORKERS", "planning threads (default: the machine's cores)",
       integer(&C::workers, 1, 256)},
      {"queue-limit", "MIRSPLAN_QUEUE_LIMIT",
       "queued plans before POST /v1/plans answers 429 (default 64)",
       integer(&C::queue_limit, 1, 1000000)},
      {"max-plans-per-token", "MIRSPLAN_MAX_PLANS_PER_TOKEN",
       "plans one bearer token may have queued or running, on all replicas, before POST "
       "/v1/plans answers 429 (default 32; 0: no limit)",
       integer(&C::max_plans_per_token, 0, 1000000)},
      {"max-plan-seconds", "MIRSPLAN_MAX_PLAN_SECONDS", "wall-time cap of one plan (default 600)",
       number(&C::max_plan_seconds, 0.001, 86400)},
      {"max-wait-seconds", "MIRSPLAN_MAX_WAIT_SECONDS", "cap of POST /v1/plans?wait= (default 60)",
       number(&C::max_wait_seconds, 0, 3600)},
      {"max-body-bytes", "MIRSPLAN_MAX_BODY_BYTES",
       "largest request body (default 67108864 = 64 MiB)",
       integer(&C::max_body_bytes, 1024, 1L << 34)},
      {"max-scene-points", "MIRSPLAN_MAX_SCENE_POINTS",
       "surface points a scene may have in all; more is a 422 (default 2000000)",
       integer(&C::max_scene_points, 1, 1000000000)},
      {"scene-cache-mb", "MIRSPLAN_SCENE_CACHE_MB",
       "MiB of built scenes kept in memory; the least recently used is evicted and rebuilt "
       "from the store when next needed (default: a quarter of the machine's or container's "
       "memory)",
       integer(&C::scene_cache_mb, 1, 1L << 30)},
      {"data-dir", "MIRSPLAN_DATA_DIR",
       "folder of the SQLite store (default ./data; :memory: keeps nothing)", text(&C::data_dir)},
      {"database", "MIRSPLAN_DATABASE",
       "postgresql://user@host:port/db (libpq's URL): scenes, plans and the queue in PostgreSQL, "
       "shared by every replica (default: SQLite in --data-dir)",
       set_database},
      {"lease-seconds", "MIRSPLAN_LEASE_SECONDS",
       "a running plan's lease: unrenewed this long, another replica re-runs it (default 30)",
       number(&C::lease_seconds, 0.5, 3600)},
      {"max-attempts", "MIRSPLAN_MAX_ATTEMPTS",
       "times a plan is started before it ends failed: interrupted (default 3)",
       integer(&C::max_attempts, 1, 100)},
      {"replica-name", "MIRSPLAN_REPLICA_NAME",
       "this replica's name in leases and logs (default: host name and process id)",
       set_replica_name},
      {"auth-token-file", "MIRSPLAN_AUTH_TOKEN_FILE",
       "file of bearer tokens, one a line as TOKEN [read|write] (read: GET only); /v1 then needs "
       "one",
       [](C& c, const std::string& v) { return c.auth_token_file = v, true; }},
      {"tls-cert", "MIRSPLAN_TLS_CERT",
       "PEM certificate (chain) to serve HTTPS with; needs --tls-key", text(&C::tls_cert)},
      {"tls-key", "MIRSPLAN_TLS_KEY", "PEM private key of --tls-cert", text(&C::tls_key)},
      {"log-format", "MIRSPLAN_LOG_FORMAT", "text (default) or json", set_log_format},
      {"shutdown-grace-seconds", "MIRSPLAN_SHUTDOWN_GRACE_SECONDS",
       "on SIGTERM, how long running plans may go on before they are cancelled (default 10); "
       "idle connections are closed at once",
       number(&C::shutdown_grace_seconds, 0, 3600)},
      {"keep-alive-seconds", "MIRSPLAN_KEEP_ALIVE_SECONDS",
       "how long an idle kept-alive connection stays open (default 120: longer than client and "
       "proxy pools keep theirs, so the client closes it; while every HTTP thread is taken, the "
       "connection idle longest is closed for a new one)",
       integer(&C::keep_alive_seconds, 1, 3600)},
      {"web-root", "MIRSPLAN_WEB_ROOT",
       "folder of the built web UI served at / (default: share/mirsplan/web of the install)",
       text(&C::web_root)},
      {"no-web", "MIRSPLAN_NO_WEB", "serve no web UI at / (a flag; its variable is 1 or 0)",
       [](C& c, const std::string& v) { return to_bool(v, &c.no_web); }, true},
      {"cors-origin", "MIRSPLAN_CORS_ORIGINS",
       "an origin (https://host[:port], or *) whose pages may call the API; repeatable "
       "(the variable takes a comma-separated list)",
       add_origins},
  };
  return table;
}

}  // namespace

std::string help_text() {
  std::string text =
      "usage: mirsplan-server [--flag value ...]\n\n"
      "The mirsplan planning service (HTTP/JSON). Every flag can also be set by\n"
      "its environment variable; a flag given on the command line wins.\n\n";
  for (const Flag& f : flags()) {
    text += "  --" + std::string(f.name) + " (" + f.env + ")\n      " + f.help + "\n";
  }
  text += "  --help\n      this text\n";
  return text;
}

std::optional<ServerConfig> parse_config(int argc, char** argv, bool* help, std::string* message) {
  ServerConfig config;
  *help = false;
  for (const Flag& f : flags()) {
    if (const char* value = std::getenv(f.env)) {
      if (!f.set(config, value)) {
        *message = std::string("invalid value for ") + f.env + ": '" + value + "'";
        return std::nullopt;
      }
    }
  }
  bool origins_from_flags = false;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--help" || word == "-h") {
      *help = true;
      return config;
    }
    std::string value;
    bool has_value = false;
    if (const auto eq = word.find('='); eq != std::string::npos) {
      value = word.substr(eq + 1), word = word.substr(0, eq), has_value = true;
    }
    const Flag* flag = nullptr;
    for (const Flag& f : flags())
      if (word == std::string("--") + f.name) flag = &f;
    if (!flag) {
      *message = "unknown flag '" + word + "' (see --help)";
      return std::nullopt;
    }
    if (flag->boolean) {
      if (!has_value) value = "1";
    } else if (!has_value) {
      if (i + 1 >= argc) {
        *message = word + " needs a value";
        return std::nullopt;
      }
      value = argv[++i];
    }
    // Repeated --cors-origin flags add up; the first replaces the variable's list.
    if (std::string(flag->name) == "cors-origin" && !origins_from_flags) {
      config.cors_origins.clear();
      origins_from_flags = true;
    }
    if (!flag->set(config, value)) {
      *message = "invalid value for " + word + ": '" + value + "'";
      return std::nullopt;
    }
  }
  if (config.tls_cert.empty() != config.tls_key.empty()) {
    *message =
        config.tls_cert.empty() ? "--tls-key needs --tls-cert" : "--tls-cert needs --tls-key";
    return std::nullopt;
  }
  if (config.workers == 0) config.workers = hardware_threads();
  return config;
}

}  // namespace mirsplan::server

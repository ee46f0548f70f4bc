// The server's settings, from flags and MIRSPLAN_* environment variables
// (flags win).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mirsplan::server {

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  int workers = 0;  // 0: the machine's cores
  std::size_t queue_limit = 64;
  long max_plans_per_token = 32;  // with --auth-token-file; 0: no limit
  double max_plan_seconds = 600;
  double max_wait_seconds = 60;
  std::size_t max_body_bytes = 64u << 20;
  std::size_t max_scene_points = 2'000'000;  // surface points of one scene, in all
  std::size_t scene_cache_mb = 0;   // built scenes kept in memory; 0: a quarter of the memory
  std::string data_dir = "./data";  // ":memory:" keeps nothing on disk
  std::string database;             // postgresql://… ; empty: SQLite in data_dir
  double lease_seconds = 30;
  int max_attempts = 3;
  std::string replica_name;  // empty: host name and process id
  std::string auth_token_file;
  std::string tls_cert, tls_key;    // PEM files: serve HTTPS (both or neither)
  std::string log_format = "text";  // text | json
  double shutdown_grace_seconds = 10;
  // An idle kept-alive connection stays open this long: longer than the
  // pools of common clients and proxies keep theirs, so that they close it
  // (connections.h).
  int keep_alive_seconds = 120;
  // Threads serving connections, one connection each (cpp-httplib's model);
  // waiting calls and event streams hold one for their length.
  std::size_t http_threads = 64;
  std::string web_root;  // the built web UI; empty: the install tree's (see web_assets.h)
  bool no_web = false;   // serve no UI at /
  std::vector<std::string> cors_origins;  // origins allowed cross-origin; "*" for any
};

// Parses argv and the environment. Returns nullopt and fills `message` on a
// usage error; `help` is set when --help was asked for.
std::optional<ServerConfig> parse_config(int argc, char** argv, bool* help, std::string* message);
std::string help_text();

}  // namespace mirsplan::server

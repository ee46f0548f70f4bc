// mirsplan-server: the planning service. Flags and environment in config.cpp.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

#include <unistd.h>

#include "server/http/auth.h"
#include "server/http/http_server.h"
#include "server/http/web_assets.h"
#include "server/jobs/job_service.h"
#include "server/process/config.h"
#include "server/process/log.h"
#include "server/process/machine_memory.h"
#include "server/process/metrics.h"
#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

using namespace mirsplan::server;

namespace {

std::string replica_name(const ServerConfig& config) {
  if (!config.replica_name.empty()) return config.replica_name;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "mirsplan");
  return std::string(host) + ":" + std::to_string(getpid());
}

// Where the store is, for the log: never a password.
std::string store_description(const ServerConfig& config) {
  if (config.database.empty()) return "data in " + config.data_dir;
  const auto scheme = config.database.find("://");
  const auto at = config.database.rfind('@');
  const auto host = at == std::string::npos ? scheme + 3 : at + 1;
  return "PostgreSQL at " + config.database.substr(host);
}

// A failure before the server serves: the message for stderr and the exit
// code (2: a flag or a file it names is wrong; 1: the store, the tokens or the port).
struct StartFailure {
  int code;
  std::string message;
};

// SIGTERM and SIGINT are taken by one thread with sigwait: they are blocked
// before any other thread starts, so every thread inherits the mask.
sigset_t block_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  return signals;
}

// The UI first: a bad --web-root stops the server before the store is touched.
std::optional<WebAssets> load_web(const ServerConfig& config) {
  try {
    const auto root = config.no_web             ? std::nullopt
                      : config.web_root.empty() ? default_web_root()
                                                : std::optional<std::string>(config.web_root);
    if (root) return WebAssets::load(*root);
    return std::nullopt;
  } catch (const std::exception& e) {
    throw StartFailure{2, std::string("--web-root: ") + e.what()};
  }
}

std::unique_ptr<httplib::Server> make_listener(const ServerConfig& config) {
  try {
    return HttpServer::make_listener(config);
  } catch (const std::exception& e) {
    throw StartFailure{2, e.what()};
  }
}

std::unique_ptr<Store> open_store(const ServerConfig& config, Authenticator& auth) {
  try {
    auto store = config.database.empty() ? open_sqlite_store(config.data_dir)
                                         : open_postgres_store(config.database);
    if (!config.auth_token_file.empty()) auth = Authenticator::from_file(config.auth_token_file);
    return store;
  } catch (const std::exception& e) {
    throw StartFailure{1, e.what()};
  }
}

void announce(const ServerConfig& config, int port, const SceneRegistry& scenes,
              const Authenticator& auth, const std::optional<WebAssets>& web) {
  const std::string scheme = config.tls_cert.empty() ? "http" : "https";
  log_info("listening on " + scheme + "://" + config.host + ":" + std::to_string(port) + " with " +
           std::to_string(config.workers) + " workers, " + store_description(config) +
           ", scene cache " + std::to_string(scenes.stats().limit_bytes >> 20) + " MiB" +
           (auth.enabled() ? ", auth on" : ", auth off") +
           (web ? ", web UI from " + web->root() : ", no web UI"));
  std::cout << "mirsplan-server listening on " << scheme << "://" << config.host << ":" << port
            << std::endl;
}

// Builds the service, serves until SIGTERM or SIGINT, and stops it: the HTTP
// side drains, running jobs get the grace period, then the listener closes.
int serve(const ServerConfig& config, sigset_t signals) {
  const std::optional<WebAssets> web = load_web(config);
  std::unique_ptr<httplib::Server> listener = make_listener(config);
  Authenticator auth;
  const std::unique_ptr<Store> store = open_store(config, auth);
  SceneRegistry scenes(*store, config.scene_cache_mb > 0 ? config.scene_cache_mb << 20
                                                         : available_memory_bytes() / 4);
  JobService jobs(
      *store, scenes,
      {config.workers, config.max_plan_seconds, config.queue_limit, config.max_plans_per_token,
       config.lease_seconds, config.max_attempts, replica_name(config)});
  Metrics metrics;
  Connections connections(config.http_threads);
  Services services{config,  *store,      scenes, jobs,
                    metrics, connections, auth,   web ? &*web : nullptr};
  HttpServer http(services, std::move(listener));
  const int port = http.bind();
  if (port < 0)
    throw StartFailure{1, "cannot listen on " + config.host + ":" + std::to_string(config.port)};
  jobs.start();
  std::thread stopper([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    log_info(std::string("received ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") +
             ", shutting down");
    // A second signal during the grace period ends the process at once.
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
    pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
    http.drain();
    jobs.shutdown(std::chrono::duration<double>(config.shutdown_grace_seconds));
    http.stop();
  });
  announce(config, port, scenes, auth, web);
  http.serve();
  stopper.join();
  log_info("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool help = false;
  std::string message;
  const auto config = parse_config(argc, argv, &help, &message);
  if (help) {
    std::fputs(help_text().c_str(), stdout);
    return 0;
  }
  if (!config) {
    std::fprintf(stderr, "mirsplan-server: %s\n", message.c_str());
    return 2;
  }
  const sigset_t signals = block_stop_signals();
  configure_logging(config->log_format);
  try {
    return serve(*config, signals);
  } catch (const StartFailure& failure) {
    std::fprintf(stderr, "mirsplan-server: %s\n", failure.message.c_str());
    return failure.code;
  }
}

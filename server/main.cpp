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
  // SIGTERM and SIGINT are taken by one thread with sigwait: block them
  // before any other thread starts, so every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  configure_logging(config->log_format);
  // The UI first: a bad --web-root stops the server before the store is touched.
  std::optional<WebAssets> web;
  try {
    const auto root = config->no_web             ? std::nullopt
                      : config->web_root.empty() ? default_web_root()
                                                 : std::optional<std::string>(config->web_root);
    if (root) web = WebAssets::load(*root);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mirsplan-server: --web-root: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<httplib::Server> listener;
  try {
    listener = HttpServer::make_listener(*config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mirsplan-server: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<Store> store;
  Authenticator auth;
  try {
    store = config->database.empty() ? open_sqlite_store(config->data_dir)
                                     : open_postgres_store(config->database);
    if (!config->auth_token_file.empty()) auth = Authenticator::from_file(config->auth_token_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mirsplan-server: %s\n", e.what());
    return 1;
  }
  SceneRegistry scenes(*store, config->scene_cache_mb > 0 ? config->scene_cache_mb << 20
                                                          : available_memory_bytes() / 4);
  JobService jobs(
      *store, scenes,
      {config->workers, config->max_plan_seconds, config->queue_limit, config->max_plans_per_token,
       config->lease_seconds, config->max_attempts, replica_name(*config)});
  Metrics metrics;
  Connections connections(config->http_threads);
  Services services{*config, *store,      scenes, jobs,
                    metrics, connections, auth,   web ? &*web : nullptr};
  HttpServer http(services, std::move(listener));
  const int port = http.bind();
  if (port < 0) {
    std::fprintf(stderr, "mirsplan-server: cannot listen on %s:%d\n", config->host.c_str(),
                 config->port);
    return 1;
  }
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
    jobs.shutdown(std::chrono::duration<double>(config->shutdown_grace_seconds));
    http.stop();
  });
  const std::string scheme = config->tls_cert.empty() ? "http" : "https";
  log_info("listening on " + scheme + "://" + config->host + ":" + std::to_string(port) + " with " +
           std::to_string(config->workers) + " workers, " + store_description(*config) +
           ", scene cache " + std::to_string(scenes.stats().limit_bytes >> 20) + " MiB" +
           (auth.enabled() ? ", auth on" : ", auth off") +
           (web ? ", web UI from " + web->root() : ", no web UI"));
  std::cout << "mirsplan-server listening on " << scheme << "://" << config->host << ":" << port
            << std::endl;
  http.serve();
  stopper.join();
  log_info("stopped");
  return 0;
}

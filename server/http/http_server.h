// The HTTP front: routes with 405 for known paths, problem+json for every
// error, request ids, bearer auth on /v1, CORS and OPTIONS, the web UI at /,
// metrics and one log line a request.
#pragma once

#include <atomic>
#include <memory>
#include <regex>

#include "server/http/http_support.h"  // before httplib.h (see there)

namespace mirsplan::server {

class HttpServer {
 public:
  // Plain HTTP, or HTTPS with --tls-cert and --tls-key. Throws
  // std::runtime_error naming the flag when the certificate or key cannot be
  // loaded (call it before anything is started, so that nothing is touched).
  static std::unique_ptr<httplib::Server> make_listener(const ServerConfig& config);
  HttpServer(Services& services, std::unique_ptr<httplib::Server> listener);
  // Binds host:port (port 0: any free one); returns the port, or -1.
  int bind();
  void serve();  // blocks until stop()
  // SIGTERM: idle connections close now, the others after their next answer
  // (which says Connection: close); requests are still answered meanwhile.
  void drain();
  // Safe before serve() has started listening: the stop is not lost.
  void stop();

 private:
  void install_routes();
  void install_hooks();
  httplib::Server::HandlerResponse before_route(const httplib::Request& req,
                                                httplib::Response& res);
  bool authorised(const httplib::Request& req, httplib::Response& res,
                  RequestContext& context) const;
  void after_answer(const httplib::Request& req, const httplib::Response& res);
  struct RouteInfo {
    std::regex pattern;
    std::string label;  // as the metrics name it
    std::string allow;  // its methods, for Allow
  };
  const RouteInfo* route_of(const std::string& path) const;
  const std::string& route_label(const std::string& path) const;
  bool origin_allowed(const std::string& origin) const;
  void add_cors_headers(const httplib::Request& req, httplib::Response& res) const;
  void answer_options(const httplib::Request& req, httplib::Response& res) const;

  Services& s_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> serving_done_{false};
  std::vector<RouteInfo> routes_;
};

}  // namespace mirsplan::server

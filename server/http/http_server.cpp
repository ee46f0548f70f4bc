#include "server/http/http_server.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

#include <sys/socket.h>

#include "server/http/compression.h"
#include "server/http/lingering_close.h"
#include "server/http/socket_lookup.h"
#include "server/http/web_assets.h"
#include "server/process/log.h"
#include "server/store/ids.h"
#include "server/store/store.h"

namespace mirsplan::server {
namespace {

// Pending connections the kernel queues before accept (capped by net.core.somaxconn).
constexpr int kListenBacklog = 512;

const std::regex kRequestId("[A-Za-z0-9._-]{1,128}");
const char* const kMethods[] = {"GET", "POST", "PUT", "PATCH", "DELETE"};

// The methods the API knows; metrics and logs name any other "other", so a
// client cannot make up label values (or break the exposition format).
bool known_method(const std::string& method) {
  for (const char* m : {"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"})
    if (method == m) return true;
  return false;
}

const char* title_for(int status) {
  switch (status) {
    case 400:
      return "Bad request";
    case 404:
      return "Not found";
    case 405:
      return "Method not allowed";
    case 413:
      return "Payload too large";
    case 414:
      return "URI too long";
    case 415:
      return "Unsupported media type";
    default:
      return status >= 500 ? "Internal error" : "Request failed";
  }
}

const char* kind_for(int status) {
  switch (status) {
    case 400:
      return "bad-request";
    case 404:
      return "not-found";
    case 405:
      return "method-not-allowed";
    case 413:
      return "payload-too-large";
    case 415:
      return "unsupported-media-type";
    default:
      return status >= 500 ? "internal" : "bad-request";
  }
}

}  // namespace

std::unique_ptr<httplib::Server> HttpServer::make_listener(const ServerConfig& config) {
  if (config.tls_cert.empty()) return std::make_unique<httplib::Server>();
  for (const auto& [flag, path] :
       {std::pair{"--tls-cert", config.tls_cert}, std::pair{"--tls-key", config.tls_key}}) {
    if (!std::ifstream(path)) throw std::runtime_error(std::string(flag) + ": cannot read " + path);
  }
  // cpp-httplib with OpenSSL: the certificate (chain) and its private key, PEM.
  auto server =
      std::make_unique<httplib::SSLServer>(config.tls_cert.c_str(), config.tls_key.c_str());
  if (!server->is_valid())
    throw std::runtime_error("--tls-cert/--tls-key: not a PEM certificate and its matching key (" +
                             config.tls_cert + ", " + config.tls_key + ")");
  return server;
}

HttpServer::HttpServer(Services& services, std::unique_ptr<httplib::Server> listener)
    : s_(services), server_(std::move(listener)) {
  // One thread a connection; waiting calls (?wait=, event streams) hold one
  // each, and idle connections make room when every thread is taken.
  server_->new_task_queue = [this] { return s_.connections.new_task_queue(); };
  // How often the accept loop, when no connection comes, lets a connection
  // still waiting for a thread look again for room (Connections::make_room).
  server_->set_idle_interval(0, 100'000);
  server_->set_payload_max_length(s_.config.max_body_bytes);
  server_->set_read_timeout(30, 0);
  server_->set_write_timeout(30, 0);
  server_->set_keep_alive_max_count(
      1000);  // clients that keep a connection should not redial every 5 requests
  // httplib writes headers and body separately; with Nagle on, each answer
  // then waits out the client's delayed ACK (~40 ms).
  server_->set_tcp_nodelay(true);
  // Longer than clients' pools keep an idle connection, so they close it, not
  // the server (issue 26); a stop closes idle ones at once (connections.h).
  server_->set_keep_alive_timeout(s_.config.keep_alive_seconds);
  install_hooks();
  install_routes();
}

const HttpServer::RouteInfo* HttpServer::route_of(const std::string& path) const {
  for (const RouteInfo& route : routes_)
    if (std::regex_match(path, route.pattern)) return &route;
  return nullptr;
}

const std::string& HttpServer::route_label(const std::string& path) const {
  static const std::string unmatched = "unmatched";
  const RouteInfo* route = route_of(path);
  return route ? route->label : unmatched;
}

bool HttpServer::origin_allowed(const std::string& origin) const {
  for (const std::string& allowed : s_.config.cors_origins)
    if (allowed == "*" || allowed == origin) return true;
  return false;
}

// CORS (Fetch standard): an allowed Origin gets Access-Control-Allow-Origin on
// every answer, errors included, so a page elsewhere can read them.
void HttpServer::add_cors_headers(const httplib::Request& req, httplib::Response& res) const {
  if (s_.config.cors_origins.empty()) return;
  const std::string origin = req.get_header_value("Origin");
  const auto& origins = s_.config.cors_origins;
  const bool any = std::find(origins.begin(), origins.end(), "*") != origins.end();
  if (!any) add_vary(res, "Origin");
  if (origin.empty() || !origin_allowed(origin)) return;
  res.set_header("Access-Control-Allow-Origin", any ? "*" : origin);
  res.set_header("Access-Control-Expose-Headers",
                 "Location, ETag, Retry-After, X-Request-Id, WWW-Authenticate");
}

// OPTIONS on a known path: 204 with Allow; a CORS preflight from an allowed
// origin also gets the methods and headers it may use. Needs no token (a
// browser sends none on a preflight).
void HttpServer::answer_options(const httplib::Request& req, httplib::Response& res) const {
  const RouteInfo* route = route_of(req.path);
  const bool web_route = s_.web && route == &routes_.back();
  if (!route || (web_route && !s_.web->find(req.path)))
    return send_problem(res, 404, "not-found", "Not found", "no route for OPTIONS " + req.path);
  const std::string allow = route->allow + ", OPTIONS";
  res.status = 204;
  res.set_header("Allow", allow);
  if (res.has_header("Access-Control-Allow-Origin") &&
      req.has_header("Access-Control-Request-Method")) {
    res.set_header("Access-Control-Allow-Methods", allow);
    res.set_header("Access-Control-Allow-Headers",
                   "Authorization, Content-Type, If-None-Match, Last-Event-ID, X-Request-Id");
    res.set_header("Access-Control-Max-Age", "600");
  }
}

void HttpServer::install_routes() {
  std::vector<Route> routes = scene_routes(s_);
  for (auto* more :
       {&scene_import_routes, &fidelity_routes, &plan_routes, &export_routes, &operation_routes})
    for (Route& r : (*more)(s_)) routes.push_back(std::move(r));
  for (const Route& route : routes) {
    std::string allow;
    for (const auto& [method, handler] : route.methods)
      allow += (allow.empty() ? "" : ", ") + method;
    routes_.push_back({std::regex(route.pattern), route.label, allow});
    for (const char* method : kMethods) {
      RouteHandler handler;
      for (const auto& [m, h] : route.methods)
        if (m == method) handler = h;
      if (!handler) {
        handler = [allow, method](const httplib::Request& req, httplib::Response& res) {
          res.set_header("Allow", allow);
          send_problem(
              res, 405, "method-not-allowed", "Method not allowed",
              std::string(method) + " is not allowed on " + req.path + "; allowed: " + allow);
        };
      }
      // A request with a body goes to the content-reader handler, which
      // reads it under the limit (read_body); one without, to the plain one.
      const httplib::Server::HandlerWithContentReader with_body =
          [this, handler, multipart = route.multipart](const httplib::Request& req,
                                                       httplib::Response& res,
                                                       const httplib::ContentReader& reader) {
            // httplib's own non-const request, handed to the handler as const.
            auto& request = const_cast<httplib::Request&>(req);
            if (read_body(request, res, reader, s_.config.max_body_bytes, multipart))
              handler(req, res);
            release_large_body(request);
          };
      const std::string m = method;
      if (m == "GET") server_->Get(route.pattern, handler);
      if (m == "POST") server_->Post(route.pattern, handler).Post(route.pattern, with_body);
      if (m == "PUT") server_->Put(route.pattern, handler).Put(route.pattern, with_body);
      if (m == "PATCH") server_->Patch(route.pattern, handler).Patch(route.pattern, with_body);
      if (m == "DELETE") server_->Delete(route.pattern, handler).Delete(route.pattern, with_body);
    }
  }
  // Last: a GET that no route above took is a file of the UI (or a 404).
  if (s_.web) {
    const WebAssets& web = *s_.web;
    routes_.push_back({std::regex("/(?!v1(/|$)).*"), "/{web asset}", "GET, HEAD"});
    server_->Get(".*", [&web](const httplib::Request& req, httplib::Response& res) {
      serve_web_asset(web, req, res);
    });
  }
}

// Every request, before its route: its id, route label and timing start, the
// server's own compression, CORS, the bearer token, and no writes once the
// server drains.
httplib::Server::HandlerResponse HttpServer::before_route(const httplib::Request& req,
                                                          httplib::Response& res) {
  using Handled = httplib::Server::HandlerResponse;
  RequestContext& context = current_request();
  context.start = std::chrono::steady_clock::now();
  s_.connections.request_started(req);
  const std::string given = req.get_header_value("X-Request-Id");
  context.request_id = std::regex_match(given, kRequestId) ? given : random_id("rq_");
  context.route = route_label(req.path);
  res.set_header("X-Request-Id", context.request_id);
  // Compression is the server's own (compression.h): httplib must not see
  // Accept-Encoding, or it brotli-compresses at its slowest setting. The
  // request object is httplib's own non-const one, handed to us as const.
  context.accepts_gzip = accepts_gzip(req.get_header_value("Accept-Encoding"));
  const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
  add_cors_headers(req, res);
  if (req.method == "OPTIONS") {
    answer_options(req, res);
    return Handled::Handled;
  }
  const bool api = req.path.rfind("/v1/", 0) == 0 || req.path == "/v1";
  if (api && s_.auth.enabled() && !authorised(req, res, context)) return Handled::Handled;
  if (api && req.method != "GET" && !s_.jobs.accepting()) {
    send_problem(res, 503, "shutting-down", "Shutting down", "the server is stopping");
    return Handled::Handled;
  }
  return Handled::Unhandled;
}

// The bearer token of a /v1 request: false, with the 401 or 403 written, when
// it has none that the server knows or its scope does not allow the method.
bool HttpServer::authorised(const httplib::Request& req, httplib::Response& res,
                            RequestContext& context) const {
  const auto caller = s_.auth.authenticate(req.get_header_value("Authorization"));
  if (!caller) {
    res.set_header("WWW-Authenticate", "Bearer realm=\"mirsplan\"");
    send_problem(res, 401, "unauthorized", "Unauthorized",
                 "this route needs Authorization: Bearer <token>");
    return false;
  }
  context.token_id = caller->token_id;
  if (!Authenticator::permits(caller->scope, req.method)) {
    send_problem(res, 403, "forbidden", "Forbidden",
                 "this token's scope is read: it may GET, not " + req.method);
    return false;
  }
  return true;
}

namespace {

// Every error answer httplib writes itself (no route, body too large,
// unparsable request) becomes problem+json too.
httplib::Server::HandlerResponse answer_httplib_error(const httplib::Request& req,
                                                      httplib::Response& res) {
  if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
  if (current_request().request_id.empty()) current_request().request_id = random_id("rq_");
  if (!res.has_header("X-Request-Id")) res.set_header("X-Request-Id", current_request().request_id);
  const std::string detail = res.status == 404   ? "no route for " + req.method + " " + req.path
                             : res.status == 413 ? "the body is larger than the server accepts"
                                                 : std::string(title_for(res.status));
  send_problem(res, res.status, kind_for(res.status), title_for(res.status), detail);
  return httplib::Server::HandlerResponse::Handled;
}

// A handler that threw: 503 when the database is away (nothing was changed,
// the client may retry), 500 for anything else, logged either way.
void answer_exception(httplib::Response& res, const std::exception_ptr& e) {
  std::string what = "unknown error";
  try {
    std::rethrow_exception(e);
  } catch (const StoreUnavailable& ex) {
    log_error(std::string("store unavailable: ") + ex.what());
    res.set_header("Retry-After", "2");
    return send_problem(res, 503, "store-unavailable", "Store unavailable",
                        "the database cannot be reached; nothing was changed, retry later");
  } catch (const std::exception& ex) {
    what = ex.what();
  } catch (...) {
  }
  log_error("handler failed: " + what);
  send_problem(res, 500, "internal", "Internal error", "the request failed inside the server");
}

}  // namespace

// Once the answer is written: the metrics and the log line, then the end of a
// connection whose body was left unread, or of any connection once the server
// drains.
void HttpServer::after_answer(const httplib::Request& req, const httplib::Response& res) {
  RequestContext& context = current_request();
  // A request httplib could not parse never reached the pre-routing hook:
  // it has no start time, and its method is whatever bytes the client sent.
  const bool parsed = context.start != std::chrono::steady_clock::time_point{};
  const double seconds =
      parsed
          ? std::chrono::duration<double>(std::chrono::steady_clock::now() - context.start).count()
          : 0.0;
  const std::string method = known_method(req.method) ? req.method : "other";
  s_.metrics.observe(context.route, method, res.status, seconds);
  log_request(context.request_id, method, parsed ? req.path : "-", res.status,
              res.body.size() + context.streamed_bytes, seconds * 1000.0, context.token_id);
  context = RequestContext{};
  if (s_.connections.request_answered()) abandon_connection();
  end_abandoned_connection(req);
}

void HttpServer::install_hooks() {
  server_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    return before_route(req, res);
  });
  server_->set_error_handler(httplib::Server::HandlerWithResponse(answer_httplib_error));
  server_->set_exception_handler([](const httplib::Request&, httplib::Response& res,
                                    std::exception_ptr e) { answer_exception(res, e); });
  server_->set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    after_answer(req, res);
  });
  // After httplib has added its own connection headers, before they are
  // written: an answer that ends its connection says so, and only so.
  server_->set_post_routing_handler([this](const httplib::Request&, httplib::Response& res) {
    if (s_.connections.draining()) replace_header(res, "Connection", "close");
    if (res.get_header_value("Connection") == "close") res.headers.erase("Keep-Alive");
  });
}

int HttpServer::bind() {
  const int port =
      s_.config.port == 0
          ? server_->bind_to_any_port(s_.config.host)
          : (server_->bind_to_port(s_.config.host, s_.config.port) ? s_.config.port : -1);
  // cpp-httplib 0.11 listens with a backlog of 5: a burst of new connections
  // beyond it waits out a SYN retransmit (1 s; the soak saw 1,023 ms). Linux
  // takes a second listen() on the socket as a new backlog.
  if (port > 0) {
    if (const auto fd = listening_socket(port)) ::listen(*fd, kListenBacklog);
    s_.connections.listening_on(port);
  }
  return port;
}

void HttpServer::serve() {
  server_->listen_after_bind();
  serving_done_ = true;
}

void HttpServer::drain() { s_.connections.drain(); }

void HttpServer::stop() {
  // httplib's stop() is a no-op until the listen loop runs; a SIGTERM that
  // comes right after bind() would otherwise be lost.
  while (!server_->is_running() && !serving_done_)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  server_->stop();
}

}  // namespace mirsplan::server

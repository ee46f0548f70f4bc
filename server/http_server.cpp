#include "server/http_server.h"

#include <regex>
#include <thread>

#include "server/ids.h"
#include "server/log.h"

namespace mirsplan::server {
namespace {

const std::regex kRequestId("[A-Za-z0-9._-]{1,128}");
const char* const kMethods[] = {"GET", "POST", "PUT", "PATCH", "DELETE"};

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

HttpServer::HttpServer(Services& services) : s_(services) {
  // Waiting calls (?wait=, event streams) hold a thread each: keep plenty.
  server_.new_task_queue = [] { return new httplib::ThreadPool(64); };
  server_.set_payload_max_length(s_.config.max_body_bytes);
  server_.set_read_timeout(30, 0);
  server_.set_write_timeout(30, 0);
  server_.set_keep_alive_max_count(
      1000);  // clients that keep a connection should not redial every 5 requests
  // httplib writes headers and body separately; with Nagle on, each answer
  // then waits out the client's delayed ACK (~40 ms).
  server_.set_tcp_nodelay(true);
  // Idle keep-alive connections hold up the end of a shutdown by this much.
  server_.set_keep_alive_timeout(2);
  install_hooks();
  install_routes();
}

const std::string& HttpServer::route_label(const std::string& path) const {
  static const std::string unmatched = "unmatched";
  for (const auto& [pattern, label] : labels_)
    if (std::regex_match(path, pattern)) return label;
  return unmatched;
}

void HttpServer::install_routes() {
  std::vector<Route> routes = scene_routes(s_);
  for (auto* more : {&scene_import_routes, &plan_routes, &operation_routes})
    for (Route& r : (*more)(s_)) routes.push_back(std::move(r));
  for (const Route& route : routes) {
    labels_.emplace_back(std::regex(route.pattern), route.label);
    std::string allow;
    for (const auto& [method, handler] : route.methods)
      allow += (allow.empty() ? "" : ", ") + method;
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
      const std::string m = method;
      if (m == "GET") server_.Get(route.pattern, handler);
      if (m == "POST") server_.Post(route.pattern, handler);
      if (m == "PUT") server_.Put(route.pattern, handler);
      if (m == "PATCH") server_.Patch(route.pattern, handler);
      if (m == "DELETE") server_.Delete(route.pattern, handler);
    }
  }
}

void HttpServer::install_hooks() {
  using Handled = httplib::Server::HandlerResponse;
  server_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    RequestContext& context = current_request();
    context.start = std::chrono::steady_clock::now();
    const std::string given = req.get_header_value("X-Request-Id");
    context.request_id = std::regex_match(given, kRequestId) ? given : random_id("rq_");
    context.route = route_label(req.path);
    res.set_header("X-Request-Id", context.request_id);
    const bool api = req.path.rfind("/v1/", 0) == 0 || req.path == "/v1";
    if (api && s_.auth.enabled() && !s_.auth.allows(req.get_header_value("Authorization"))) {
      res.set_header("WWW-Authenticate", "Bearer realm=\"mirsplan\"");
      send_problem(res, 401, "unauthorized", "Unauthorized",
                   "this route needs Authorization: Bearer <token>");
      return Handled::Handled;
    }
    if (api && req.method != "GET" && !s_.plans.accepting()) {
      send_problem(res, 503, "shutting-down", "Shutting down", "the server is stopping");
      return Handled::Handled;
    }
    return Handled::Unhandled;
  });
  // Every error answer httplib writes itself (no route, body too large,
  // unparsable request) becomes problem+json too.
  server_.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req,
                                                                    httplib::Response& res) {
    if (!res.body.empty()) return Handled::Unhandled;
    if (current_request().request_id.empty()) current_request().request_id = random_id("rq_");
    if (!res.has_header("X-Request-Id"))
      res.set_header("X-Request-Id", current_request().request_id);
    const std::string detail = res.status == 404   ? "no route for " + req.method + " " + req.path
                               : res.status == 413 ? "the body is larger than the server accepts"
                                                   : std::string(title_for(res.status));
    send_problem(res, res.status, kind_for(res.status), title_for(res.status), detail);
    return Handled::Handled;
  }));
  server_.set_exception_handler([](const httplib::Request&, httplib::Response& res,
                                   std::exception_ptr e) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& ex) {
      what = ex.what();
    } catch (...) {
    }
    log_error("handler failed: " + what);
    send_problem(res, 500, "internal", "Internal error", "the request failed inside the server");
  });
  server_.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    RequestContext& context = current_request();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - context.start).count();
    s_.metrics.observe(context.route, req.method, res.status, seconds);
    log_request(context.request_id, req.method, req.path, res.status, res.body.size(),
                seconds * 1000.0);
    context = RequestContext{};
  });
}

int HttpServer::bind() {
  if (s_.config.port == 0) return server_.bind_to_any_port(s_.config.host);
  return server_.bind_to_port(s_.config.host, s_.config.port) ? s_.config.port : -1;
}

void HttpServer::serve() {
  server_.listen_after_bind();
  serving_done_ = true;
}

void HttpServer::stop() {
  // httplib's stop() is a no-op until the listen loop runs; a SIGTERM that
  // comes right after bind() would otherwise be lost.
  while (!server_.is_running() && !serving_done_)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  server_.stop();
}

}  // namespace mirsplan::server

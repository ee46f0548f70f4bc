// What every route handler shares: the services, the per-request context,
// and the helpers that write JSON and problem+json answers.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/errors.h>

#include "server/http/auth.h"
#include "server/http/connections.h"
#include "server/jobs/job_service.h"
#include "server/process/config.h"
#include "server/process/metrics.h"
#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

// Eigen (through the headers above) before httplib: <resolv.h>, which httplib
// pulls in, defines a macro `_res` that breaks Eigen's headers when they come
// after it. So this one include stays out of clang-format's sorting.
// clang-format off
#include <httplib.h>
// clang-format on

namespace mirsplan::server {

class WebAssets;

struct Services {
  const ServerConfig& config;
  Store& store;
  SceneRegistry& scenes;
  JobService& jobs;
  Metrics& metrics;
  Connections& connections;  // the HTTP connections and their threads
  const Authenticator& auth;
  const WebAssets* web;  // the UI served at /; nullptr for none
};

// The request being handled on this thread (set before routing).
struct RequestContext {
  std::string request_id;
  std::string route = "unmatched";
  std::chrono::steady_clock::time_point start;
  bool accepts_gzip = false;  // from Accept-Encoding, which httplib does not see (compression.h)
  std::string token_id;       // the caller's token, as logs name it (auth.h)
  // The body bytes a content provider (an event stream) wrote: such an
  // answer has no res.body, and the provider runs on the request's thread.
  std::size_t streamed_bytes = 0;
};
RequestContext& current_request();

// Sets a header once, replacing any value it had.
void replace_header(httplib::Response& res, const std::string& name, const std::string& value);
// Adds a field to Vary, after those it names already (one Vary header).
void add_vary(httplib::Response& res, const std::string& field);
// Sets the body, gzipped (fast) when the client accepts gzip and it is worth
// it (compression.h); a compressed answer's ETag, if set, is made weak.
void set_body(httplib::Response& res, const std::string& body, const std::string& content_type);
void send_json(httplib::Response& res, int status, const std::string& body);
void send_json(httplib::Response& res, int status, const api::json& body);
void send_problem(httplib::Response& res, int status, const std::string& kind,
                  const std::string& title, const std::string& detail,
                  const std::vector<api::FieldError>& errors = {});
void send_validation_problem(httplib::Response& res, const api::ValidationError& e);

// A scene's path (its id the first match) and the 404 for an id no scene has.
constexpr const char* kScenePath = R"(/v1/scenes/(sc_[0-9a-f]{32}))";
void scene_not_found(httplib::Response& res, const std::string& id);

// Milliseconds since `start`, and as a log line writes them ("12 ms").
double ms_since(std::chrono::steady_clock::time_point start);
std::string ms_text(double ms);

// Reads the body into req.body (a multipart one into req.files) through
// httplib's content reader, refusing it with 413 as soon as it passes
// `max_bytes`: a chunked body, whose length nobody declared, is never buffered
// past the limit. false when an error answer has been written.
// A route that takes no multipart body reads one as plain bytes, so that its
// own media type check answers (415).
bool read_body(httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader,
               std::size_t max_bytes, bool multipart);

// Frees a body of 1 MiB or more once its request has been answered, and
// gives the memory its handling freed back to the system (heap.h).
void release_large_body(httplib::Request& req);

// The body as JSON, after the checks every JSON body gets (415 without an
// application/json Content-Type, 400 when it does not parse). nullopt when
// an error answer has been written.
std::optional<api::json> json_body(const httplib::Request& req, httplib::Response& res);
// The Content-Type without its parameters, spaces or upper case:
// "multipart/form-data" for "Multipart/Form-Data; boundary=x".
std::string media_type(const httplib::Request& req);
// Only the check before the parse (415), for a route that reads the text
// itself; false when an error answer has been written.
bool json_body_acceptable(const httplib::Request& req, httplib::Response& res);

// Whether the request's If-None-Match names `etag` (or is "*"); weak
// comparison (RFC 9110 13.1.2), so a W/ prefix on either side is ignored.
bool etag_matches(const httplib::Request& req, const std::string& etag);

// A query parameter as an integer in [min, max], or the fallback; nullopt
// (and a 400 written) when it is malformed.
std::optional<long> integer_parameter(const httplib::Request& req, httplib::Response& res,
                                      const std::string& name, long fallback, long min, long max);

using RouteHandler = std::function<void(const httplib::Request&, httplib::Response&)>;
struct Route {
  std::string pattern;  // regex for httplib
  std::string label;    // the route as the metrics name it, e.g. /v1/plans/{id}
  std::vector<std::pair<std::string, RouteHandler>> methods;
  bool multipart = false;  // takes multipart/form-data bodies (parsed into req.files)
};

std::vector<Route> scene_routes(Services& s);
std::vector<Route> scene_import_routes(Services& s);
std::vector<Route> plan_routes(Services& s);  // /v1/plans and /v1/port-searches
// GET /v1/plans/{id}/export: a finished plan as a file (routes_export.cpp).
std::vector<Route> export_routes(Services& s);
// POST /v1/scenes/{id}/fidelity and GET /v1/scenes/{id}/sources (routes_fidelity.cpp).
std::vector<Route> fidelity_routes(Services& s);
std::vector<Route> operation_routes(Services& s);
// GET of anything else: a file of the web UI, or a 404 problem.
void serve_web_asset(const WebAssets& web, const httplib::Request& req, httplib::Response& res);

}  // namespace mirsplan::server

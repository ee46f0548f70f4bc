#include "server/http/http_support.h"

#include <cstdlib>

#include <mirsplan/api/resources.h>

#include "server/http/compression.h"
#include "server/http/header_text.h"
#include "server/http/lingering_close.h"
#include "server/process/heap.h"

namespace mirsplan::server {

RequestContext& current_request() {
  thread_local RequestContext context;
  return context;
}

void replace_header(httplib::Response& res, const std::string& name, const std::string& value) {
  res.headers.erase(name);
  res.set_header(name, value);
}

void add_vary(httplib::Response& res, const std::string& field) {
  const std::string vary = res.get_header_value("Vary");
  replace_header(res, "Vary", vary.empty() ? field : vary + ", " + field);
}

void set_body(httplib::Response& res, const std::string& body, const std::string& content_type) {
  if (body.size() < kCompressMinBytes) return res.set_content(body, content_type);
  add_vary(res, "Accept-Encoding");
  if (!current_request().accepts_gzip) return res.set_content(body, content_type);
  res.set_content(gzip(body, 1), content_type);
  res.set_header("Content-Encoding", "gzip");
  const std::string etag = res.get_header_value("ETag");
  if (!etag.empty() && etag.rfind("W/", 0) != 0) replace_header(res, "ETag", "W/" + etag);
}

void send_json(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  set_body(res, body, "application/json");
}

void send_json(httplib::Response& res, int status, const api::json& body) {
  send_json(res, status, body.dump());
}

void send_problem(httplib::Response& res, int status, const std::string& kind,
                  const std::string& title, const std::string& detail,
                  const std::vector<api::FieldError>& errors) {
  res.status = status;
  res.set_content(
      api::problem_to_json(kind, title, status, detail, errors, current_request().request_id)
          .dump(-1, ' ', false, api::json::error_handler_t::replace),
      "application/problem+json");
}

void send_validation_problem(httplib::Response& res, const api::ValidationError& e) {
  send_problem(res, 422, "validation", "The document is invalid",
               std::to_string(e.errors().size()) + " error(s); see errors", e.errors());
}

void scene_not_found(httplib::Response& res, const std::string& id) {
  send_problem(res, 404, "not-found", "Not found", "no scene with id '" + id + "'");
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string ms_text(double ms) { return std::to_string(static_cast<long>(ms + 0.5)) + " ms"; }

std::string media_type(const httplib::Request& req) {
  const std::string type = req.get_header_value("Content-Type");
  return squeezed_lower(type.substr(0, type.find(';')));
}

bool read_body(httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader,
               std::size_t max_bytes, bool multipart) {
  // RFC 9112 section 6.3: a request with neither Content-Length nor
  // Transfer-Encoding has no body. httplib would read one until the client
  // closes (or its read timeout), holding the client's answer back that long.
  if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) return true;
  std::size_t bytes = 0;
  bool too_large = false;
  const auto take = [&](std::size_t n) {
    bytes += n;
    too_large = bytes > max_bytes;
    return !too_large;
  };
  bool read;
  if (multipart && req.is_multipart_form_data()) {
    auto part = req.files.end();
    read = reader(
        [&](const httplib::MultipartFormData& header) {
          part = req.files.emplace(header.name, header);
          return true;
        },
        [&](const char* data, std::size_t n) {
          return take(n) && (part->second.content.append(data, n), true);
        });
  } else {
    // httplib reads a body by its Content-Type: a multipart one on a route
    // that takes none is read as bytes, with the type hidden for the read.
    const std::string type = req.get_header_value("Content-Type");
    const bool hide = req.is_multipart_form_data();
    if (hide) req.headers.erase("Content-Type");
    read = reader([&](const char* data, std::size_t n) {
      return take(n) && (req.body.append(data, n), true);
    });
    if (hide) req.headers.emplace("Content-Type", type);
  }
  if (read) return true;
  // What is left of the body must never be read as the next request.
  abandon_connection();
  // httplib sets 413 itself for a declared Content-Length over the limit,
  // and 400 for a multipart body without a boundary.
  if (too_large || res.status == 413) {
    send_problem(
        res, 413, "payload-too-large", "Payload too large",
        "the body is larger than the server accepts (" + std::to_string(max_bytes) + " bytes)");
  } else {
    send_problem(res, 400, "bad-request", "Bad request",
                 req.is_multipart_form_data() ? "the multipart body could not be read"
                                              : "the body could not be read");
  }
  res.set_header("Connection", "close");
  return false;
}

void release_large_body(httplib::Request& req) {
  std::size_t bytes = req.body.size();
  for (const auto& [name, part] : req.files) bytes += part.content.size();
  if (bytes < (std::size_t(1) << 20)) return;
  std::string().swap(req.body);
  req.files.clear();
  release_free_memory();
}

bool json_body_acceptable(const httplib::Request& req, httplib::Response& res) {
  if (media_type(req) != "application/json") {
    send_problem(
        res, 415, "unsupported-media-type", "Unsupported media type",
        "the body must be application/json, got '" + req.get_header_value("Content-Type") + "'");
    return false;
  }
  return true;
}

std::optional<api::json> json_body(const httplib::Request& req, httplib::Response& res) {
  if (!json_body_acceptable(req, res)) return std::nullopt;
  try {
    return api::parse_json_text(req.body);
  } catch (const api::ValidationError& e) {
    // A syntax error, too deep a nesting or a duplicate key: the text is not
    // a JSON document we read (400); an overflowing number is a bad value (422).
    const bool syntax = !e.errors().empty() && e.errors()[0].pointer.empty();
    if (syntax) {
      send_problem(res, 400, "malformed-json", "Malformed JSON", e.errors()[0].message, e.errors());
    } else {
      send_validation_problem(res, e);
    }
    return std::nullopt;
  }
}

std::optional<long> integer_parameter(const httplib::Request& req, httplib::Response& res,
                                      const std::string& name, long fallback, long min, long max) {
  if (!req.has_param(name.c_str())) return fallback;
  const std::string text = req.get_param_value(name.c_str());
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < min || value > max) {
    send_problem(
        res, 400, "bad-request", "Bad query parameter",
        name + " must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
    return std::nullopt;
  }
  return value;
}

bool etag_matches(const httplib::Request& req, const std::string& etag) {
  const auto opaque = [](std::string tag) {
    if (tag.rfind("W/", 0) == 0) tag.erase(0, 2);
    return tag;
  };
  for (const std::string& piece : comma_list(req.get_header_value("If-None-Match"))) {
    const std::string tag = trimmed(piece);
    if (tag == "*" || (!tag.empty() && opaque(tag) == opaque(etag))) return true;
  }
  return false;
}

}  // namespace mirsplan::server

// The web UI's files at /: from memory (web_assets.h), with their content
// type, ETag and cache policy. Hashed assets are cached for a year; the
// rest (index.html) is revalidated, so a new build shows on the next load.
#include "server/http/http_support.h"
#include "server/http/web_assets.h"

namespace mirsplan::server {

void serve_web_asset(const WebAssets& web, const httplib::Request& req, httplib::Response& res) {
  const WebAsset* asset = web.find(req.path);
  if (!asset)
    return send_problem(res, 404, "not-found", "Not found", "no route for GET " + req.path);
  const bool packed = !asset->gzipped.empty() && current_request().accepts_gzip;
  // The gzipped bytes are another representation: their tag is weak (as nginx does).
  const std::string etag = packed ? "W/" + asset->etag : asset->etag;
  res.set_header("ETag", etag);
  if (!asset->gzipped.empty()) add_vary(res, "Accept-Encoding");
  res.set_header("Cache-Control", asset->cache_control);
  res.set_header("X-Content-Type-Options", "nosniff");
  if (asset->content_type.rfind("text/html", 0) == 0) {
    // The page loads only its own files and talks only to this origin.
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' data: blob:; style-src 'self' "
                   "'unsafe-inline'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'");
    res.set_header("Referrer-Policy", "no-referrer");
  }
  if (etag_matches(req, etag)) {
    res.status = 304;
    return;
  }
  res.status = 200;
  res.set_content(packed ? asset->gzipped : asset->body, asset->content_type);
  if (packed) res.set_header("Content-Encoding", "gzip");
}

}  // namespace mirsplan::server

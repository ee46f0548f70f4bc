// The built web UI (clients/web), read into memory once at start-up and
// served at / by path lookup only: no file is opened per request, so no
// request path can reach outside the folder, and every file's ETag is
// computed once.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace mirsplan::server {

struct WebAsset {
  std::string body;
  std::string gzipped;  // the body gzipped once at load (level 9); empty when not worth it
  std::string content_type;
  std::string etag;           // strong: a hash of the body, quoted
  std::string cache_control;  // assets/ (hashed names): a year, immutable; the rest: no-cache
};

class WebAssets {
 public:
  // Every regular file below `root`, by its URL path ("/index.html",
  // "/assets/index-3f2a.js"). Throws std::runtime_error when `root` has no
  // index.html.
  static WebAssets load(const std::string& root);
  // The asset for a request path; "/" and any path ending in "/" mean its index.html.
  const WebAsset* find(const std::string& path) const;
  std::size_t size() const { return assets_.size(); }
  const std::string& root() const { return root_; }

 private:
  std::string root_;
  std::map<std::string, WebAsset> assets_;
};

// Where the UI is when --web-root is not given: share/mirsplan/web beside the
// executable's bin/ (an install), else the build tree's clients/web/dist.
// nullopt when neither holds an index.html.
std::optional<std::string> default_web_root();

// "text/javascript; charset=utf-8" for "app.js"; application/octet-stream when unknown.
std::string content_type_for(const std::string& path);
// Text, JSON, JavaScript and SVG: worth gzipping (images and fonts are compressed already).
bool compressible(const std::string& content_type);

}  // namespace mirsplan::server

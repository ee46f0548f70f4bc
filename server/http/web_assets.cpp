#include "server/http/web_assets.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "server/http/compression.h"

namespace mirsplan::server {
namespace fs = std::filesystem;
namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return text.str();
}

// FNV-1a, 64 bits: enough to tell two versions of one file apart.
std::string etag_of(const std::string& body) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : body) h = (h ^ c) * 1099511628211ull;
  char text[24];
  std::snprintf(text, sizeof text, "\"%016llx\"", static_cast<unsigned long long>(h));
  return text;
}

bool has_index(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "index.html", ec);
}

}  // namespace

std::string content_type_for(const std::string& path) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".webmanifest", "application/manifest+json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".woff2", "font/woff2"},
      {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
  };
  const auto it = types.find(fs::path(path).extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool compressible(const std::string& content_type) {
  return content_type.rfind("text/", 0) == 0 || content_type.rfind("application/json", 0) == 0 ||
         content_type.rfind("application/manifest+json", 0) == 0 || content_type == "image/svg+xml";
}

WebAssets WebAssets::load(const std::string& root) {
  if (!has_index(root)) throw std::runtime_error("no index.html in the web root " + root);
  WebAssets web;
  web.root_ = root;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string path = "/" + fs::relative(entry.path(), root).generic_string();
    WebAsset asset;
    asset.body = read_file(entry.path());
    asset.content_type = content_type_for(path);
    asset.etag = etag_of(asset.body);
    if (compressible(asset.content_type) && asset.body.size() >= kCompressMinBytes) {
      std::string packed = gzip(asset.body, 9);
      if (packed.size() < asset.body.size()) asset.gzipped = std::move(packed);
    }
    // Vite puts every file whose name carries its content hash under assets/.
    asset.cache_control =
        path.rfind("/assets/", 0) == 0 ? "public, max-age=31536000, immutable" : "no-cache";
    web.assets_.emplace(path, std::move(asset));
  }
  return web;
}

const WebAsset* WebAssets::find(const std::string& path) const {
  const std::string key = !path.empty() && path.back() == '/' ? path + "index.html" : path;
  const auto it = assets_.find(key);
  return it == assets_.end() ? nullptr : &it->second;
}

std::optional<std::string> default_web_root() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "mirsplan" / "web";
    if (has_index(installed)) return installed.string();
  }
#ifdef MIRSPLAN_BUILD_WEB_ROOT
  if (has_index(MIRSPLAN_BUILD_WEB_ROOT)) return std::string(MIRSPLAN_BUILD_WEB_ROOT);
#endif
  return std::nullopt;
}

}  // namespace mirsplan::server

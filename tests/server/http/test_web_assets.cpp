// The web UI's files as the server serves them: paths, types, tags, cache policy.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "server/http/web_assets.h"

namespace mirsplan::server {
namespace {

namespace fs = std::filesystem;

TEST(WebAssets, EveryFileByItsPathWithTypeTagAndCachePolicy) {
  const fs::path root = fs::temp_directory_path() / ("mirsplan-web-" + std::to_string(::getpid()));
  fs::create_directories(root / "assets");
  std::ofstream(root / "index.html") << "<!doctype html>";
  std::ofstream(root / "assets" / "index-abc123.js") << "export {};";
  std::ofstream(root / "assets" / "index-def456.js") << "export {};";
  const WebAssets web = WebAssets::load(root.string());
  EXPECT_EQ(web.size(), 3u);
  const WebAsset* index = web.find("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index, web.find("/index.html"));
  EXPECT_EQ(index->body, "<!doctype html>");
  EXPECT_EQ(index->content_type, "text/html; charset=utf-8");
  EXPECT_EQ(index->cache_control, "no-cache");
  const WebAsset* script = web.find("/assets/index-abc123.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(script->cache_control, "public, max-age=31536000, immutable");
  // The tag depends on the content only: two files with one body share it.
  EXPECT_EQ(script->etag, web.find("/assets/index-def456.js")->etag);
  EXPECT_NE(script->etag, index->etag);
  EXPECT_EQ(script->etag.size(), 18u);
  for (const char* missing :
       {"/assets/", "/index.htm", "assets/index-abc123.js", "/../index.html", ""})
    EXPECT_EQ(web.find(missing), nullptr) << missing;
  fs::remove(root / "index.html");
  EXPECT_THROW(WebAssets::load(root.string()), std::runtime_error);
  EXPECT_THROW(WebAssets::load((root / "nothing").string()), std::runtime_error);
  fs::remove_all(root);
}

TEST(WebAssets, ContentTypesByExtension) {
  EXPECT_EQ(content_type_for("/a/b.css"), "text/css; charset=utf-8");
  EXPECT_EQ(content_type_for("/logo.svg"), "image/svg+xml");
  EXPECT_EQ(content_type_for("/shot.png"), "image/png");
  EXPECT_EQ(content_type_for("/x.wasm"), "application/wasm");
  EXPECT_EQ(content_type_for("/index.js.map"), "application/json");
  EXPECT_EQ(content_type_for("/LICENSE"), "application/octet-stream");
  EXPECT_EQ(content_type_for("/archive.tar.gz"), "application/octet-stream");
}

}  // namespace
}  // namespace mirsplan::server

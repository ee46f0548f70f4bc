// The server's pieces on their own: flags and environment, the worker pool,
// bearer tokens, compression and the web UI's files (the stores: test_store.cpp).
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <zlib.h>

#include <mirsplan/api/resources.h>
#include <mirsplan/thread_pool.h>

#include "server/auth.h"
#include "server/compression.h"
#include "server/config.h"
#include "server/header_text.h"
#include "server/web_assets.h"
#include "server/worker_priority.h"

namespace mirsplan::server {
namespace {

namespace fs = std::filesystem;

std::optional<ServerConfig> parse(std::vector<std::string> words, std::string* message = nullptr) {
  std::vector<char*> argv;
  static std::string name = "mirsplan-server";
  argv.push_back(name.data());
  for (auto& w : words) argv.push_back(w.data());
  bool help = false;
  std::string ignored;
  return parse_config(static_cast<int>(argv.size()), argv.data(), &help,
                      message ? message : &ignored);
}

TEST(ServerConfig, DefaultsFlagsAndEnvironment) {
  const auto defaults = parse({});
  ASSERT_TRUE(defaults);
  EXPECT_EQ(defaults->host, "127.0.0.1");
  EXPECT_EQ(defaults->port, 8080);
  EXPECT_EQ(defaults->queue_limit, 64u);
  EXPECT_EQ(defaults->data_dir, "./data");
  EXPECT_GE(defaults->workers, 1);
  EXPECT_EQ(defaults->keep_alive_seconds, 120);
  ::setenv("MIRSPLAN_PORT", "9000", 1);
  ::setenv("MIRSPLAN_WORKERS", "3", 1);
  const auto from_env = parse({"--port", "9100", "--log-format=json"});
  ::unsetenv("MIRSPLAN_PORT");
  ::unsetenv("MIRSPLAN_WORKERS");
  ASSERT_TRUE(from_env);
  EXPECT_EQ(from_env->port, 9100);  // the flag wins
  EXPECT_EQ(from_env->workers, 3);
  EXPECT_EQ(from_env->log_format, "json");
}

TEST(ServerConfig, BadFlagsAreNamed) {
  std::string message;
  EXPECT_FALSE(parse({"--port", "70000"}, &message));
  EXPECT_NE(message.find("--port"), std::string::npos) << message;
  EXPECT_FALSE(parse({"--colour", "red"}, &message));
  EXPECT_NE(message.find("unknown flag '--colour'"), std::string::npos) << message;
  EXPECT_FALSE(parse({"--log-format", "xml"}, &message));
  EXPECT_FALSE(parse({"--keep-alive-seconds", "0"}, &message));
  EXPECT_NE(message.find("--keep-alive-seconds"), std::string::npos) << message;
  EXPECT_FALSE(parse({"--workers"}, &message));
  EXPECT_NE(message.find("needs a value"), std::string::npos) << message;
  EXPECT_NE(help_text().find("MIRSPLAN_QUEUE_LIMIT"), std::string::npos);
}

TEST(ServerConfig, WebAndCorsFlags) {
  const auto defaults = parse({});
  ASSERT_TRUE(defaults);
  EXPECT_EQ(defaults->web_root, "");
  EXPECT_FALSE(defaults->no_web);
  EXPECT_TRUE(defaults->cors_origins.empty());
  const auto flags =
      parse({"--web-root", "/srv/ui", "--no-web", "--cors-origin", "http://a.example:5173",
             "--cors-origin=https://b.example,http://[::1]:8000"});
  ASSERT_TRUE(flags);
  EXPECT_EQ(flags->web_root, "/srv/ui");
  EXPECT_TRUE(flags->no_web);
  EXPECT_EQ(flags->cors_origins,
            (std::vector<std::string>{"http://a.example:5173", "https://b.example",
                                      "http://[::1]:8000"}));
  std::string message;
  EXPECT_FALSE(parse({"--no-web=maybe"}, &message));
  EXPECT_NE(message.find("--no-web"), std::string::npos) << message;
  for (const char* bad : {"a.example", "http://a.example/", "http://a.example:5173/x", "*,", ""}) {
    EXPECT_FALSE(parse({"--cors-origin", bad}, &message)) << bad;
    EXPECT_NE(message.find("--cors-origin"), std::string::npos) << message;
  }
  // The variable takes a list; a flag replaces it, and repeated flags add up.
  ::setenv("MIRSPLAN_CORS_ORIGINS", "http://a.example,*", 1);
  ::setenv("MIRSPLAN_NO_WEB", "true", 1);
  const auto from_env = parse({});
  const auto replaced =
      parse({"--cors-origin", "http://c.example", "--cors-origin", "http://d.example"});
  ::unsetenv("MIRSPLAN_CORS_ORIGINS");
  ::unsetenv("MIRSPLAN_NO_WEB");
  ASSERT_TRUE(from_env && replaced);
  EXPECT_EQ(from_env->cors_origins, (std::vector<std::string>{"http://a.example", "*"}));
  EXPECT_TRUE(from_env->no_web);
  EXPECT_EQ(replaced->cors_origins,
            (std::vector<std::string>{"http://c.example", "http://d.example"}));
}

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

TEST(HeaderText, CommaListTrimmedSqueezedLower) {
  EXPECT_EQ(comma_list("a, b,"), (std::vector<std::string>{"a", " b", ""}));
  EXPECT_EQ(comma_list(""), (std::vector<std::string>{""}));
  EXPECT_EQ(comma_list("one"), (std::vector<std::string>{"one"}));
  EXPECT_EQ(trimmed(" \t\"x\" \r\n"), "\"x\"");
  EXPECT_EQ(trimmed(" \t "), "");
  EXPECT_EQ(squeezed_lower(" Gzip ; Q=0 "), "gzip;q=0");
}

TEST(Compression, AcceptEncodingAndGzipStream) {
  for (const char* yes : {"gzip", "GZIP", "deflate, gzip;q=0.5", "br, *", "x-gzip", " gzip ; q=1 "})
    EXPECT_TRUE(accepts_gzip(yes)) << yes;
  for (const char* no : {"", "br", "identity", "gzip;q=0", "*;q=0", "*, gzip;q=0", "deflate"})
    EXPECT_FALSE(accepts_gzip(no)) << no;
  const std::string text(5000, 'a');
  const std::string packed = gzip(text, 1);
  ASSERT_GE(packed.size(), 18u);
  EXPECT_EQ(static_cast<unsigned char>(packed[0]), 0x1f);  // RFC 1952 magic
  EXPECT_EQ(static_cast<unsigned char>(packed[1]), 0x8b);
  EXPECT_LT(packed.size(), 100u);
  // The trailer: CRC-32 and the length mod 2^32, little-endian.
  const auto le32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(packed[at + k]);
    return v;
  };
  EXPECT_EQ(le32(packed.size() - 4), 5000u);
  EXPECT_EQ(le32(packed.size() - 8), crc32(0L, reinterpret_cast<const Bytef*>(text.data()), 5000));
}

TEST(Authenticator, AcceptsExactlyTheListedTokensWithTheirScopes) {
  const fs::path file =
      fs::temp_directory_path() / ("mirsplan-tokens-" + std::to_string(::getpid()));
  std::ofstream(file) << "# operators\nalpha-123\n\n  beta-456 write \nviewer-789 read\n";
  const Authenticator auth = Authenticator::from_file(file.string());
  EXPECT_TRUE(auth.enabled());
  const auto allows = [&](const std::string& header) {
    return auth.authenticate(header).has_value();
  };
  EXPECT_EQ(auth.authenticate("Bearer alpha-123")->scope, Scope::write);  // the default
  EXPECT_EQ(auth.authenticate("Bearer beta-456")->scope, Scope::write);
  EXPECT_EQ(auth.authenticate("Bearer viewer-789")->scope, Scope::read);
  EXPECT_FALSE(allows("Bearer alpha-12"));
  EXPECT_FALSE(allows("Bearer alpha-1234"));
  EXPECT_FALSE(allows("alpha-123"));
  EXPECT_FALSE(allows("Bearer "));
  EXPECT_FALSE(allows("Bearer # operators"));
  EXPECT_FALSE(allows("Bearer viewer-789 read"));
  EXPECT_FALSE(Authenticator().enabled());
  // read: GET and HEAD; write: everything.
  EXPECT_TRUE(Authenticator::permits(Scope::read, "GET"));
  EXPECT_TRUE(Authenticator::permits(Scope::read, "HEAD"));
  for (const char* method : {"POST", "DELETE", "PUT", "PATCH"}) {
    EXPECT_FALSE(Authenticator::permits(Scope::read, method)) << method;
    EXPECT_TRUE(Authenticator::permits(Scope::write, method)) << method;
  }
  // The id the logs use: `printf alpha-123 | sha256sum` begins 656014958bb9.
  EXPECT_EQ(token_id("alpha-123"), "tk_656014958bb9");
  EXPECT_EQ(auth.authenticate("Bearer alpha-123")->token_id, token_id("alpha-123"));
  EXPECT_NE(token_id("alpha-123"), token_id("beta-456"));
  // A bad scope or a third word names the line, and never echoes the token.
  for (const char* text : {"ok-1\nsecret-2 admin\n", "ok-1\nsecret-2 read now\n"}) {
    std::ofstream(file) << text;
    try {
      Authenticator::from_file(file.string());
      ADD_FAILURE() << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("secret-2"), std::string::npos) << e.what();
    }
  }
  std::ofstream(file) << "# nothing\n";
  EXPECT_THROW(Authenticator::from_file(file.string()), std::runtime_error);
  fs::remove(file);
}

TEST(ThreadPool, RunsEveryTaskOnceAndWaitsForThem) {
  const ThreadPool pool(3);
  EXPECT_EQ(pool.concurrency(), 3);
  std::vector<std::atomic<int>> ran(100);
  pool.run(100, [&](int i) { ++ran[i]; });
  for (const auto& r : ran) EXPECT_EQ(r.load(), 1);
  pool.run(0, [&](int) { ADD_FAILURE(); });
}

TEST(ThreadPool, APlanOnEveryThreadStillFinishesItsTasks) {
  // One thread, busy with a job that splits off tasks: the job runs them itself.
  const ThreadPool pool(1);
  std::promise<int> done;
  pool.post([&] {
    std::atomic<int> sum{0};
    pool.run(10, [&](int i) { sum += i; });
    done.set_value(sum);
  });
  auto result = done.get_future();
  ASSERT_EQ(result.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_EQ(result.get(), 45);
}

TEST(ThreadPool, TasksUseTheOtherThreads) {
  const ThreadPool pool(2);
  std::mutex m;
  std::set<std::thread::id> threads;
  std::atomic<int> waiting{0};
  // Each of two tasks waits until both have started, so they must run at once.
  pool.run(2, [&](int) {
    {
      std::lock_guard lock(m);
      threads.insert(std::this_thread::get_id());
    }
    ++waiting;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (waiting < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  });
  EXPECT_EQ(waiting.load(), 2);
  EXPECT_EQ(threads.size(), 2u);
}

TEST(WorkerPriority, LowersOnlyTheCallingThreadOnce) {
  const auto nice_of = [] {
    return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  };
  const int main_before = nice_of();
  int first = 0, second = 0, before = 0;
  std::thread worker([&] {
    before = nice_of();
    server::lower_worker_priority();
    first = nice_of();
    server::lower_worker_priority();  // once per thread
    second = nice_of();
  });
  worker.join();
  EXPECT_EQ(first, std::min(19, before + server::kWorkerNiceness));
  EXPECT_EQ(second, first);
  EXPECT_EQ(nice_of(), main_before);  // the other threads keep theirs
}

TEST(PlanState, NamesRoundTripAndUnknownNamesAreRefused) {
  const char* names[] = {"queued", "running", "succeeded", "failed", "cancelled"};
  int i = 0;
  for (const api::PlanState state : api::kPlanStates) {
    EXPECT_STREQ(api::plan_state_name(state), names[i++]);
    EXPECT_EQ(api::parse_plan_state(api::plan_state_name(state)), state);
  }
  EXPECT_EQ(api::parse_plan_state("done"), std::nullopt);
  EXPECT_EQ(api::parse_plan_state("Queued"), std::nullopt);
  EXPECT_FALSE(api::is_final(api::PlanState::queued));
  EXPECT_FALSE(api::is_final(api::PlanState::running));
  EXPECT_TRUE(api::is_final(api::PlanState::succeeded));
  EXPECT_TRUE(api::is_final(api::PlanState::failed));
  EXPECT_TRUE(api::is_final(api::PlanState::cancelled));
}

}  // namespace
}  // namespace mirsplan::server

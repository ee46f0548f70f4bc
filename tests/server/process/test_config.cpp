// The server's flags and environment variables: defaults, precedence and named errors.
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/process/config.h"

namespace mirsplan::server {
namespace {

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

}  // namespace
}  // namespace mirsplan::server

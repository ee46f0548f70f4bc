// Bearer tokens from a file: exact matches, scopes, ids for the logs.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "server/http/auth.h"

namespace mirsplan::server {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace mirsplan::server

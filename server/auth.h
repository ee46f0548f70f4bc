// Bearer-token authentication for /v1: tokens from a file, one a line,
// compared in constant time so response timing reveals nothing of a token.
#pragma once

#include <string>
#include <vector>

namespace mirsplan::server {

class Authenticator {
 public:
  Authenticator() = default;  // no tokens: authentication off
  // Throws std::runtime_error when the file cannot be read or holds no token.
  static Authenticator from_file(const std::string& path);
  bool enabled() const { return !tokens_.empty(); }
  // `header` is the Authorization header's value.
  bool allows(const std::string& header) const;

 private:
  std::vector<std::string> tokens_;
};

}  // namespace mirsplan::server

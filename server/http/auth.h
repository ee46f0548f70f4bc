// Bearer-token authentication for /v1: tokens from a file, one a line with
// an optional scope, compared in constant time so response timing reveals
// nothing of a token. Logs name a token by its id, never by the token.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mirsplan::server {

// write: every method; read: GET and HEAD only (a viewing UI's token).
enum class Scope { read, write };

struct Caller {
  Scope scope;
  std::string token_id;  // token_id() of the token it presented
};

class Authenticator {
 public:
  Authenticator() = default;  // no tokens: authentication off
  // Lines "TOKEN [read|write]" ('#' starts a comment; the scope defaults to
  // write). Throws std::runtime_error naming the line when one is malformed,
  // or when the file cannot be read or holds no token.
  static Authenticator from_file(const std::string& path);
  bool enabled() const { return !tokens_.empty(); }
  // `header` is the Authorization header's value; nullopt: not a listed token.
  std::optional<Caller> authenticate(const std::string& header) const;
  static bool permits(Scope scope, const std::string& method);

 private:
  struct Entry {
    std::string token;
    Scope scope;
    std::string id;
  };
  std::vector<Entry> tokens_;
};

// "tk_" and the first 12 hex digits of the token's SHA-256: enough to tell
// tokens apart in logs, nothing to recover one from.
std::string token_id(const std::string& token);

}  // namespace mirsplan::server

#include "server/http/auth.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <openssl/evp.h>

#include "server/http/header_text.h"

namespace mirsplan::server {
namespace {

// Equal in time that depends only on the lengths, not on where they differ.
bool equal_in_constant_time(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

}  // namespace

std::string token_id(const std::string& token) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(token.data(), token.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 is not available");
  static const char* hex = "0123456789abcdef";
  std::string id = "tk_";
  for (unsigned int i = 0; i < 6; ++i) {
    id += hex[digest[i] >> 4];
    id += hex[digest[i] & 15];
  }
  return id;
}

Authenticator Authenticator::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the auth token file '" + path + "'");
  Authenticator auth;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string token, scope, extra;
    words >> token >> scope >> extra;
    const auto where = [&] { return "'" + path + "' line " + std::to_string(number); };
    if (!extra.empty() || (!scope.empty() && scope != "read" && scope != "write"))
      throw std::runtime_error("the auth token file " + where() +
                               ": expected TOKEN [read|write]");  // never echo the token
    auth.tokens_.push_back({token, scope == "read" ? Scope::read : Scope::write, token_id(token)});
  }
  if (auth.tokens_.empty())
    throw std::runtime_error("the auth token file '" + path + "' holds no token");
  return auth;
}

std::optional<Caller> Authenticator::authenticate(const std::string& header) const {
  const std::string prefix = "Bearer ";
  if (header.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string token = trimmed(header.substr(prefix.size()));
  const Entry* match = nullptr;
  for (const Entry& e : tokens_)  // every entry compared: no early exit
    if (equal_in_constant_time(token, e.token)) match = &e;
  if (!match || token.empty()) return std::nullopt;
  return Caller{match->scope, match->id};
}

bool Authenticator::permits(Scope scope, const std::string& method) {
  return scope == Scope::write || method == "GET" || method == "HEAD";
}

}  // namespace mirsplan::server

#include "server/auth.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "server/header_text.h"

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

Authenticator Authenticator::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the auth token file '" + path + "'");
  Authenticator auth;
  for (std::string line; std::getline(in, line);) {
    line = trimmed(line);
    if (!line.empty() && line[0] != '#') auth.tokens_.push_back(line);
  }
  if (auth.tokens_.empty())
    throw std::runtime_error("the auth token file '" + path + "' holds no token");
  return auth;
}

bool Authenticator::allows(const std::string& header) const {
  const std::string prefix = "Bearer ";
  if (header.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string token = trimmed(header.substr(prefix.size()));
  bool ok = false;
  for (const std::string& t : tokens_) ok |= equal_in_constant_time(token, t);  // no early exit
  return ok && !token.empty();
}

}  // namespace mirsplan::server

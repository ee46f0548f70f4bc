#include <cstdlib>
#include <sstream>

#include "clients/cli/commands.h"

namespace mirsplan::cli {

Arguments::Arguments(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    std::string word = argv[i];
    if (word.rfind("--", 0) != 0) {
      positional_.push_back(word);
      continue;
    }
    const auto eq = word.find('=');
    if (eq != std::string::npos) {
      options_[word.substr(2, eq - 2)] = word.substr(eq + 1);
    } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
      options_[word.substr(2)] = std::string(argv[++i]);
    } else {
      options_[word.substr(2)] = std::nullopt;
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) {
  const auto it = options_.find(name);
  if (it == options_.end()) return std::nullopt;
  used_[name] = true;
  if (!it->second) throw UsageError("--" + name + " needs a value");
  return it->second;
}

bool Arguments::flag(const std::string& name) {
  const auto it = options_.find(name);
  if (it == options_.end()) return false;
  used_[name] = true;
  if (it->second) {
    // "--json x": the word after a flag is positional, not its value.
    positional_.insert(positional_.begin(), *it->second);
    it->second.reset();
  }
  return true;
}

std::string Arguments::required(const std::string& name) {
  const auto v = value(name);
  if (!v) throw UsageError("--" + name + " is required");
  return *v;
}

long Arguments::integer(const std::string& name, long fallback, long min, long max) {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || n < min || n > max)
    throw UsageError("--" + name + " must be an integer from " + std::to_string(min) + " to " +
                     std::to_string(max) + ", got '" + *v + "'");
  return n;
}

void Arguments::finish() const {
  for (const auto& [name, value] : options_)
    if (!used_.count(name)) throw UsageError("unknown option --" + name);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

}  // namespace mirsplan::cli

#include "tests/support/test_paths.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mirsplan::test {

std::string source_dir() { return MIRSPLAN_SOURCE_DIR; }

std::string shared_dir() {
  if (const char* env = std::getenv("MIRSPLAN_SHARED_DIR")) return env;
  return MIRSPLAN_DEFAULT_SHARED_DIR;
}

std::string hubmap_dir() { return shared_dir() + "/anatomy/hubmap-vh-male"; }

std::string cli_path() { return MIRSPLAN_CLI_PATH; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace mirsplan::test

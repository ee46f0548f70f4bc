#include <cstdio>
#include <exception>

#include "clients/cli/commands.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {

int run_command(const char* name, const std::function<void()>& parse,
                const std::function<int()>& run) {
  try {
    parse();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mirsplan %s: %s\n", name, e.what());
    return 2;
  }
  try {
    return run();
  } catch (const InputError&) {
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mirsplan %s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace mirsplan::cli

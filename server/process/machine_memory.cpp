#include "server/process/machine_memory.h"

#include <fstream>
#include <string>

#include <unistd.h>

namespace mirsplan::server {

namespace {

// A cgroup limit file holds a byte count, or "max" (v2) or a huge number (v1)
// when there is no limit; 0 for either of those and for a missing file.
std::size_t cgroup_limit(const char* path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  try {
    return static_cast<std::size_t>(std::stoull(text));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

std::size_t available_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  std::size_t bytes = pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) : 0;
  for (const char* path :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    const std::size_t limit = cgroup_limit(path);
    if (limit > 0 && (bytes == 0 || limit < bytes)) bytes = limit;
  }
  return bytes > 0 ? bytes : std::size_t(4) << 30;  // unknown: assume 4 GiB
}

}  // namespace mirsplan::server

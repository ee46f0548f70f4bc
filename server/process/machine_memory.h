// The memory this process may use: the machine's physical memory, or less
// when a cgroup (a container's --memory) limits it. The scene cache's default
// is a quarter of it.
#pragma once

#include <cstddef>

namespace mirsplan::server {

std::size_t available_memory_bytes();

}  // namespace mirsplan::server

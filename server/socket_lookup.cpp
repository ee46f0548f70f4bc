#include "server/socket_lookup.h"

#include <cstdlib>

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <sys/socket.h>

namespace mirsplan::server {

std::optional<int> find_descriptor(const std::function<bool(int fd)>& match) {
  DIR* fds = opendir("/proc/self/fd");
  if (!fds) return std::nullopt;
  std::optional<int> found;
  while (const dirent* entry = readdir(fds)) {
    char* end = nullptr;
    const long fd = std::strtol(entry->d_name, &end, 10);
    if (end == entry->d_name || *end != '\0' || fd == dirfd(fds)) continue;
    if (match(static_cast<int>(fd))) {
      found = static_cast<int>(fd);
      break;
    }
  }
  closedir(fds);
  return found;
}

std::optional<int> listening_socket(int port) {
  return find_descriptor([port](int fd) {
    int listening = 0;
    socklen_t size = sizeof listening;
    if (getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &size) != 0 || !listening)
      return false;
    sockaddr_storage local{};
    socklen_t local_size = sizeof local;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_size) != 0) return false;
    if (local.ss_family == AF_INET)
      return ntohs(reinterpret_cast<const sockaddr_in&>(local).sin_port) == port;
    if (local.ss_family == AF_INET6)
      return ntohs(reinterpret_cast<const sockaddr_in6&>(local).sin6_port) == port;
    return false;
  });
}

}  // namespace mirsplan::server

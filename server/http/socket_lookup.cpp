#include "server/http/socket_lookup.h"

#include <cstdlib>

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

namespace mirsplan::server {
namespace {

// Calls `visit` on each open descriptor (not the directory's own) until it returns false.
void each_descriptor(const std::function<bool(int fd)>& visit) {
  DIR* fds = opendir("/proc/self/fd");
  if (!fds) return;
  while (const dirent* entry = readdir(fds)) {
    char* end = nullptr;
    const long fd = std::strtol(entry->d_name, &end, 10);
    if (end == entry->d_name || *end != '\0' || fd == dirfd(fds)) continue;
    if (!visit(static_cast<int>(fd))) break;
  }
  closedir(fds);
}

// The address (no zone) and port of an IPv4 or IPv6 socket address.
std::optional<std::pair<std::string, int>> endpoint(const sockaddr_storage& a) {
  char text[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    return std::pair{std::string(text), static_cast<int>(ntohs(v4.sin_port))};
  }
  if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    return std::pair{std::string(text), static_cast<int>(ntohs(v6.sin6_port))};
  }
  return std::nullopt;
}

std::optional<std::pair<std::string, int>> local_endpoint(int fd) {
  sockaddr_storage local{};
  socklen_t size = sizeof local;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &size) != 0) return std::nullopt;
  return endpoint(local);
}

std::optional<int> local_port(int fd) {
  const auto local = local_endpoint(fd);
  return local ? std::optional<int>(local->second) : std::nullopt;
}

// The key of a connected TCP socket whose local port is `port` (any, if -1).
std::optional<std::string> key_on_port(int fd, int port) {
  const auto local = local_endpoint(fd);
  if (!local || (port >= 0 && local->second != port)) return std::nullopt;
  sockaddr_storage peer{};
  socklen_t size = sizeof peer;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &size) != 0) return std::nullopt;
  const auto remote = endpoint(peer);
  if (!remote) return std::nullopt;
  return connection_key(local->first, local->second, remote->first, remote->second);
}

}  // namespace

std::optional<int> find_descriptor(const std::function<bool(int fd)>& match) {
  std::optional<int> found;
  each_descriptor([&](int fd) {
    if (match(fd)) found = fd;
    return !found;
  });
  return found;
}

std::optional<int> listening_socket(int port) {
  return find_descriptor([port](int fd) {
    int listening = 0;
    socklen_t size = sizeof listening;
    if (getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &size) != 0 || !listening)
      return false;
    return local_port(fd) == port;
  });
}

std::string connection_key(const std::string& local_address, int local_port,
                           const std::string& peer_address, int peer_port) {
  // getnameinfo, which httplib uses, adds a zone to a link-local address.
  const auto bare = [](const std::string& a) { return a.substr(0, a.find('%')); };
  return bare(local_address) + " " + std::to_string(local_port) + " " + bare(peer_address) + " " +
         std::to_string(peer_port);
}

std::optional<std::string> connection_key(int fd) { return key_on_port(fd, -1); }

std::vector<ConnectionSocket> connections_on(int port) {
  std::vector<ConnectionSocket> found;
  each_descriptor([&](int fd) {
    if (auto key = key_on_port(fd, port)) found.push_back({fd, std::move(*key)});
    return true;
  });
  return found;
}

bool shutdown_connection(int fd, const std::string& key) {
  const int pinned = ::dup(fd);
  if (pinned < 0) return false;
  const bool same = connection_key(pinned) == key;
  if (same) ::shutdown(pinned, SHUT_RDWR);
  ::close(pinned);
  return same;
}

std::optional<ConnectionActivity> connection_activity(int fd) {
  tcp_info info{};
  socklen_t size = sizeof info;
  int unread = 0;
  if (getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &size) != 0 || ioctl(fd, FIONREAD, &unread) != 0)
    return std::nullopt;
  return ConnectionActivity{static_cast<long>(info.tcpi_last_data_recv),
                            static_cast<long>(info.tcpi_last_data_sent), unread};
}

}  // namespace mirsplan::server

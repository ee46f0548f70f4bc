#include "server/http/lingering_close.h"

#include <chrono>
#include <optional>
#include <string>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "server/http/socket_lookup.h"

namespace mirsplan::server {

namespace {

// A worker thread handles one request at a time, from its headers to the
// logger call after its answer, so the mark can live with the thread.
thread_local bool abandoned = false;

// How long an abandoned connection is drained: nginx's defaults are 30 s in
// all and 5 s of silence; a refused upload should not hold a thread that
// long, and a client that read "Connection: close" stops within a round trip.
constexpr auto kDrainTotal = std::chrono::seconds(5);
constexpr int kDrainIdleMs = 1000;

// httplib (0.11) shows a handler neither the socket nor the stream, only the
// two endpoints, and its per-connection function is private. A TCP
// connection is one pair of endpoints, so its socket is the open descriptor
// with both.
std::optional<int> socket_of(const httplib::Request& req) {
  const std::string key =
      connection_key(req.local_addr, req.local_port, req.remote_addr, req.remote_port);
  return find_descriptor([&key](int fd) { return connection_key(fd) == key; });
}

}  // namespace

void abandon_connection() { abandoned = true; }

bool end_abandoned_connection(const httplib::Request& req) {
  if (!abandoned) return false;
  abandoned = false;
  const std::optional<int> sock = socket_of(req);
  if (!sock) return true;  // no socket (an in-memory stream): nothing to end
  ::shutdown(*sock, SHUT_WR);
  const auto deadline = std::chrono::steady_clock::now() + kDrainTotal;
  char discard[16384];
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd fd{*sock, POLLIN, 0};
    if (::poll(&fd, 1, kDrainIdleMs) <= 0) break;               // silent for a second
    if (::recv(*sock, discard, sizeof discard, 0) <= 0) break;  // the client closed
  }
  // Whatever arrives from here on is never parsed: httplib's next read sees
  // the end of the stream and closes the connection.
  ::shutdown(*sock, SHUT_RD);
  return true;
}

}  // namespace mirsplan::server

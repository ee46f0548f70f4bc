// Finding one of the process's own sockets. cpp-httplib 0.11 shows the code
// around it neither the listening socket nor a connection's: this finds them
// among the open descriptors, for the rare moments that need one (a refused
// body, the listen backlog, closing idle connections).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mirsplan::server {

// The first open descriptor for which `match` holds (descriptor order).
std::optional<int> find_descriptor(const std::function<bool(int fd)>& match);

// The listening TCP socket bound to `port`.
std::optional<int> listening_socket(int port);

// A TCP connection named by its two endpoints, "LOCAL-ADDRESS LOCAL-PORT
// PEER-ADDRESS PEER-PORT", addresses as inet_ntop writes them. One pair of
// endpoints is one connection, so the name finds its socket.
std::string connection_key(const std::string& local_address, int local_port,
                           const std::string& peer_address, int peer_port);
// The key of a connected TCP socket; nullopt for anything else.
std::optional<std::string> connection_key(int fd);

// The connected TCP sockets whose local port is `port`, with their keys: a
// server's connections (its listening socket is not connected).
struct ConnectionSocket {
  int fd;
  std::string key;
};
std::vector<ConnectionSocket> connections_on(int port);

// Shuts down (both ways) the connection `key`, if `fd` is still its socket.
// Safe against the descriptor having been closed and reused meanwhile: the
// socket is pinned by a dup of its own before it is checked.
bool shutdown_connection(int fd, const std::string& key);

// How long ago a connection last received and last sent data (the kernel's
// TCP_INFO, in ms) and the bytes received but not yet read.
struct ConnectionActivity {
  long received_ms_ago = 0;
  long sent_ms_ago = 0;
  long unread_bytes = 0;
};
std::optional<ConnectionActivity> connection_activity(int fd);

}  // namespace mirsplan::server

// Finding one of the process's own sockets. cpp-httplib 0.11 shows the code
// around it neither the listening socket nor a connection's: this finds them
// among the open descriptors, for the rare moments that need one.
#pragma once

#include <functional>
#include <optional>

namespace mirsplan::server {

// The first open descriptor for which `match` holds (descriptor order).
std::optional<int> find_descriptor(const std::function<bool(int fd)>& match);

// The listening TCP socket bound to `port`.
std::optional<int> listening_socket(int port);

}  // namespace mirsplan::server

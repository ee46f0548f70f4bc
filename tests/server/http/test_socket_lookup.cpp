// The server's own sockets found among its descriptors (socket_lookup.h), on
// real loopback connections.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "server/http/socket_lookup.h"

namespace mirsplan::server {
namespace {

// A listening socket on a free loopback port, a client connected to it and
// the server's end of that connection.
struct Loopback {
  int listener = -1, client = -1, server = -1, port = 0;
  Loopback() {
    listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in at{};
    at.sin_family = AF_INET;
    at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof at;
    if (::bind(listener, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0 ||
        ::listen(listener, 4) != 0 ||
        ::getsockname(listener, reinterpret_cast<sockaddr*>(&at), &size) != 0)
      return;
    port = ntohs(at.sin_port);
    client = ::socket(AF_INET, SOCK_STREAM, 0);
    if (::connect(client, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) return;
    server = ::accept(listener, nullptr, nullptr);
  }
  ~Loopback() {
    for (int fd : {server, client, listener})
      if (fd >= 0) ::close(fd);
  }
  int client_port() const {
    sockaddr_in mine{};
    socklen_t size = sizeof mine;
    ::getsockname(client, reinterpret_cast<sockaddr*>(&mine), &size);
    return ntohs(mine.sin_port);
  }
};

// Whether the client sees the end of the stream within half a second.
bool client_sees_end(int client) {
  timeval wait{0, 500'000};
  ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  char byte;
  return ::recv(client, &byte, 1, 0) == 0;
}

TEST(SocketLookup, FindsTheListenerAndTheConnectionsOnAPort) {
  Loopback net;
  ASSERT_GE(net.server, 0);
  EXPECT_EQ(listening_socket(net.port), net.listener);
  // The server's end has the port as its local one; the client's end and the
  // listener (not connected) are not among the connections.
  const std::string key = connection_key("127.0.0.1", net.port, "127.0.0.1", net.client_port());
  const std::vector<ConnectionSocket> on_port = connections_on(net.port);
  ASSERT_EQ(on_port.size(), 1u);
  EXPECT_EQ(on_port[0].fd, net.server);
  EXPECT_EQ(on_port[0].key, key);
  EXPECT_EQ(connection_key(net.server), key);
  // httplib's getnameinfo may add a zone to an address; the key leaves it out.
  EXPECT_EQ(connection_key("fe80::1%eth0", 80, "fe80::2%eth0", 5000), "fe80::1 80 fe80::2 5000");
  EXPECT_EQ(connection_key(net.listener), std::nullopt);
  EXPECT_EQ(connection_key(STDIN_FILENO), std::nullopt);
}

TEST(SocketLookup, ActivitySaysWhatIsUnreadAndWhichWayDataWentLast) {
  Loopback net;
  ASSERT_GE(net.server, 0);
  // Apart from the connection's start by more than the kernel's clock tick.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ASSERT_EQ(::send(net.client, "hello", 5, 0), 5);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  auto activity = connection_activity(net.server);
  ASSERT_TRUE(activity);
  EXPECT_EQ(activity->unread_bytes, 5);
  // Received after anything was sent: a request arriving.
  EXPECT_LT(activity->received_ms_ago, activity->sent_ms_ago);
  char buffer[5];
  ASSERT_EQ(::recv(net.server, buffer, 5, 0), 5);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ASSERT_EQ(::send(net.server, "answer", 6, 0), 6);
  activity = connection_activity(net.server);
  ASSERT_TRUE(activity);
  EXPECT_EQ(activity->unread_bytes, 0);
  // The answer went out last: the connection is idle since then.
  EXPECT_LE(activity->sent_ms_ago, activity->received_ms_ago);
  EXPECT_GE(activity->received_ms_ago, 20);
  EXPECT_EQ(connection_activity(net.listener), std::nullopt);
}

TEST(SocketLookup, ShutsDownOnlyTheConnectionItNames) {
  Loopback net;
  ASSERT_GE(net.server, 0);
  const std::string key = *connection_key(net.server);
  // A descriptor that now holds another connection is left alone.
  EXPECT_FALSE(shutdown_connection(net.server, "127.0.0.1 1 127.0.0.1 2"));
  EXPECT_FALSE(client_sees_end(net.client));
  EXPECT_FALSE(shutdown_connection(STDIN_FILENO, key));
  EXPECT_TRUE(shutdown_connection(net.server, key));
  EXPECT_TRUE(client_sees_end(net.client));
  // The descriptor itself stays open for its owner to close.
  EXPECT_EQ(connection_key(net.server), key);
}

}  // namespace
}  // namespace mirsplan::server

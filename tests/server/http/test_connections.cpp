// Connections (connections.h) serving a real cpp-httplib server on loopback:
// the room a connection gets when every thread holds an idle one, and drain().
// Also run under TSan (thread_tests).
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

// clang-format off
#include <httplib.h>
// clang-format on

#include "server/http/connections.h"

namespace mirsplan::server {
namespace {

constexpr std::size_t kThreads = 4;

// An httplib server whose connections run on `connections`, wired as HttpServer wires it.
struct LoopbackServer {
  Connections connections{kThreads};
  httplib::Server http;
  std::thread serving;
  int port = -1;
  LoopbackServer() {
    http.new_task_queue = [this] { return connections.new_task_queue(); };
    http.set_keep_alive_timeout(120);
    http.set_idle_interval(0, 100'000);
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response&) {
      connections.request_started(req);
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.set_logger([this](const httplib::Request&, const httplib::Response&) {
      connections.request_answered();
    });
    http.Get("/hello", [](const httplib::Request&, httplib::Response& res) {
      res.set_content("hello", "text/plain");
    });
    port = http.bind_to_any_port("127.0.0.1");
    connections.listening_on(port);
    serving = std::thread([this] { http.listen_after_bind(); });
    while (!http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~LoopbackServer() {
    http.stop();
    serving.join();
  }
  // Whether every connection is idle within two seconds: a client has its
  // answer a moment before the server's logger marks the connection idle.
  bool idle();
  // A keep-alive client that has had one answer.
  std::unique_ptr<httplib::Client> kept_client() {
    auto client = std::make_unique<httplib::Client>("127.0.0.1", port);
    client->set_keep_alive(true);
    const auto res = client->Get("/hello");
    EXPECT_TRUE(res && res->status == 200);
    return client;
  }
};

// Polls `done` for up to two seconds.
template <typename F>
bool within_two_seconds(F done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool LoopbackServer::idle() {
  return within_two_seconds([this] { return connections.stats().busy == 0; });
}

TEST(Connections, ANewConnectionGetsTheThreadOfTheOneIdleLongest) {
  LoopbackServer server;
  std::vector<std::unique_ptr<httplib::Client>> idle;
  for (std::size_t i = 0; i < kThreads; ++i) {
    idle.push_back(server.kept_client());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(within_two_seconds([&] { return server.connections.stats().open == kThreads; }));
  EXPECT_TRUE(server.idle());
  // Every thread holds an idle connection; one more is answered now, not
  // after their 120 s.
  const auto start = std::chrono::steady_clock::now();
  auto extra = server.kept_client();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  const Connections::Stats stats = server.connections.stats();
  EXPECT_EQ(stats.threads, kThreads);
  EXPECT_EQ(stats.closed_for_room, 1u);
  EXPECT_EQ(stats.closed_for_shutdown, 0u);
  EXPECT_EQ(stats.waiting, 0u);
}

TEST(Connections, DrainClosesTheIdleOnesAndEndsEachOtherAfterItsAnswer) {
  LoopbackServer server;
  std::vector<std::unique_ptr<httplib::Client>> idle;
  for (std::size_t i = 0; i < 3; ++i) idle.push_back(server.kept_client());
  EXPECT_TRUE(within_two_seconds([&] { return server.connections.stats().open == 3; }));
  EXPECT_TRUE(server.idle());
  EXPECT_FALSE(server.connections.draining());
  server.connections.drain();
  EXPECT_TRUE(server.connections.draining());
  EXPECT_EQ(server.connections.stats().closed_for_shutdown, 3u);
  // Their threads are free again once httplib sees the ends.
  EXPECT_TRUE(within_two_seconds([&] { return server.connections.stats().open == 0; }));
  // A request still gets its answer, and request_answered() says to end the connection.
  httplib::Client late("127.0.0.1", server.port);
  const auto res = late.Get("/hello");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->body, "hello");
  EXPECT_EQ(server.connections.stats().closed_for_room, 0u);
}

}  // namespace
}  // namespace mirsplan::server

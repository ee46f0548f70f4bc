// The server's HTTP connections: the threads they run on, which of them are
// idle, and closing idle ones when a thread is needed or the server stops.
//
// cpp-httplib 0.11 runs a connection on one thread of its task queue for the
// connection's whole life; between requests the thread waits (polling every
// 10 ms) until the next request or the keep-alive timeout. Idle connections
// are kept long (--keep-alive-seconds, 120 s by default) so that a client's
// connection pool, not the server, ends them: a server that closes an idle
// connection races the client that is just sending a request on it (issue
// 26). Kept that long, idle connections would hold every thread, so:
// - a connection that finds every thread taken closes the connection idle
//   longest, the way nginx reuses its keep-alive connections when it runs out;
// - drain() (SIGTERM) closes the idle ones at once and every other one as
//   soon as its answer is written, so a stop does not wait out the timeout.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

// Declared only: httplib.h must come after Eigen's headers (http_support.h).
namespace httplib {
class TaskQueue;
struct Request;
}  // namespace httplib

namespace mirsplan::server {

class Connections {
 public:
  explicit Connections(std::size_t threads);
  ~Connections();
  Connections(const Connections&) = delete;
  Connections& operator=(const Connections&) = delete;

  // The port the server listens on: its connections are the sockets with it.
  void listening_on(int port);
  // For httplib::Server::new_task_queue: a queue whose jobs (connections) run
  // on this object's threads. httplib owns and deletes it.
  httplib::TaskQueue* new_task_queue();

  // Called on the connection's thread: the request's headers are read (the
  // pre-routing hook), and its answer is written (the logger). In between
  // the connection is busy and never closed for being idle.
  void request_started(const httplib::Request& req);
  // Returns whether the connection is to end after this answer (draining).
  bool request_answered();

  // From now on no connection stays idle: the idle ones are closed now, and
  // each busy one once its answer is written (its answer says
  // Connection: close). For SIGTERM; the server still answers meanwhile.
  void drain();
  bool draining() const;

  struct Stats {
    std::size_t threads = 0;
    std::size_t open = 0;                   // connections on a thread
    std::size_t busy = 0;                   // of those, between a request's headers and its answer
    std::size_t waiting = 0;                // accepted, waiting for a thread
    std::uint64_t closed_for_room = 0;      // idle ones closed for a waiting connection
    std::uint64_t closed_for_shutdown = 0;  // idle ones closed by drain() or the stop
  };
  Stats stats() const;

 private:
  class Queue;
  enum class Reason { room, shutdown };
  void enqueue(std::function<void()> job);
  void make_room();
  void shutdown();
  void run_thread();
  // Unmarks the busy connection of the calling thread, if any (mutex_ held).
  void release_busy();
  // Closes up to `at_most` idle connections, longest idle first; returns how many.
  std::size_t close_idle(std::size_t at_most, Reason reason);

  const std::size_t thread_count_;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  std::size_t free_threads_ = 0;
  std::size_t open_ = 0;
  // Idle closes asked for room that no thread has answered yet by ending a
  // connection: a waiting connection is not given a second one.
  std::size_t room_pending_ = 0;
  bool stopping_ = false;
  bool draining_ = false;
  int port_ = -1;
  std::multiset<std::string> busy_;  // connection keys (socket_lookup.h)
  std::uint64_t closed_for_room_ = 0, closed_for_shutdown_ = 0;
};

}  // namespace mirsplan::server

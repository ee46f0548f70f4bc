#include "server/http/connections.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "server/http/socket_lookup.h"

// clang-format off
#include <httplib.h>
// clang-format on

namespace mirsplan::server {
namespace {

// The connection this thread serves, while one of its requests is busy.
thread_local std::string busy_key;

// How often a stop looks again for connections that became idle.
constexpr auto kStopPoll = std::chrono::milliseconds(20);

}  // namespace

class Connections::Queue : public httplib::TaskQueue {
 public:
  explicit Queue(Connections& owner) : owner_(owner) {}
  void enqueue(std::function<void()> job) override { owner_.enqueue(std::move(job)); }
  void shutdown() override { owner_.shutdown(); }
  // httplib calls this when no connection came for its idle interval: a
  // connection still waiting for a thread gets another chance at room.
  void on_idle() override { owner_.make_room(); }

 private:
  Connections& owner_;
};

Connections::Connections(std::size_t threads) : thread_count_(std::max<std::size_t>(threads, 1)) {}

Connections::~Connections() {
  if (!threads_.empty()) shutdown();
}

void Connections::listening_on(int port) {
  std::lock_guard lock(mutex_);
  port_ = port;
}

httplib::TaskQueue* Connections::new_task_queue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = false;
  }
  // A thread counts as free from its start, not from when it first waits: a
  // connection that arrives while the threads are still starting must not
  // close an idle one for room it already has.
  while (threads_.size() < thread_count_) {
    {
      std::lock_guard lock(mutex_);
      ++free_threads_;
    }
    threads_.emplace_back([this] { run_thread(); });
  }
  return new Queue(*this);
}

void Connections::run_thread() {
  std::unique_lock lock(mutex_);
  for (;;) {  // free (counted in free_threads_) until it takes a job
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    --free_threads_;
    // Connections accepted before the stop still run: httplib ends them at once.
    if (jobs_.empty()) return;
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    ++open_;
    lock.unlock();
    job();  // the whole connection, until httplib closes its socket
    lock.lock();
    --open_;
    if (room_pending_ > 0) --room_pending_;
    // A request whose answer was never logged (httplib gave up on it).
    release_busy();
    ++free_threads_;
  }
}

void Connections::release_busy() {
  if (busy_key.empty()) return;
  if (const auto it = busy_.find(busy_key); it != busy_.end()) busy_.erase(it);
  busy_key.clear();
}

void Connections::enqueue(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  make_room();
}

void Connections::make_room() {
  std::size_t needed = 0;
  {
    std::lock_guard lock(mutex_);
    const std::size_t covered = free_threads_ + room_pending_;
    if (jobs_.size() <= covered) return;
    needed = jobs_.size() - covered;
    room_pending_ += needed;
  }
  const std::size_t closed = close_idle(needed, Reason::room);
  std::lock_guard lock(mutex_);
  // Room not found now is looked for again at the next connection or idle tick.
  room_pending_ -= std::min(room_pending_, needed - closed);
}

void Connections::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  // Busy connections end after their answer (httplib's stop); idle ones would
  // wait out the keep-alive timeout, so they are closed as they are found.
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (open_ == 0 && jobs_.empty()) break;
    }
    close_idle(std::numeric_limits<std::size_t>::max(), Reason::shutdown);
    std::this_thread::sleep_for(kStopPoll);
  }
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

void Connections::request_started(const httplib::Request& req) {
  std::string key =
      connection_key(req.local_addr, req.local_port, req.remote_addr, req.remote_port);
  std::lock_guard lock(mutex_);
  busy_.insert(key);
  busy_key = std::move(key);
}

bool Connections::request_answered() {
  std::lock_guard lock(mutex_);
  release_busy();
  // Read under the same lock as drain() sets it: either drain()'s scan sees
  // this connection idle, or this answer sees the drain.
  return draining_;
}

void Connections::drain() {
  {
    std::lock_guard lock(mutex_);
    draining_ = true;
  }
  close_idle(std::numeric_limits<std::size_t>::max(), Reason::shutdown);
}

bool Connections::draining() const {
  std::lock_guard lock(mutex_);
  return draining_;
}

std::size_t Connections::close_idle(std::size_t at_most, Reason reason) {
  int port;
  {
    std::lock_guard lock(mutex_);
    port = port_;
  }
  if (port < 0 || at_most == 0) return 0;
  struct Idle {
    int fd;
    std::string key;
    long idle_ms;
  };
  std::vector<Idle> idle;
  for (ConnectionSocket& socket : connections_on(port)) {
    const auto activity = connection_activity(socket.fd);
    if (!activity) continue;
    // Bytes waiting, or data received after the last answer went out: a
    // request is arriving (its headers are not all read yet).
    if (activity->unread_bytes > 0 || activity->received_ms_ago < activity->sent_ms_ago) continue;
    idle.push_back({socket.fd, std::move(socket.key),
                    std::min(activity->received_ms_ago, activity->sent_ms_ago)});
  }
  std::stable_sort(idle.begin(), idle.end(),
                   [](const Idle& a, const Idle& b) { return a.idle_ms > b.idle_ms; });
  std::size_t closed = 0;
  for (const Idle& connection : idle) {
    if (closed == at_most) break;
    std::lock_guard lock(mutex_);
    // Busy is checked last, under the lock that request_started takes.
    if (busy_.count(connection.key)) continue;
    if (!shutdown_connection(connection.fd, connection.key)) continue;
    ++closed;
    ++(reason == Reason::room ? closed_for_room_ : closed_for_shutdown_);
  }
  return closed;
}

Connections::Stats Connections::stats() const {
  std::lock_guard lock(mutex_);
  Stats s;
  s.closed_for_room = closed_for_room_;
  s.closed_for_shutdown = closed_for_shutdown_;
  s.threads = thread_count_;
  s.open = open_;
  s.busy = busy_.size();
  s.waiting = jobs_.size();
  return s;
}

}  // namespace mirsplan::server

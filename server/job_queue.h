// The queue of plan jobs between the HTTP handlers and the workers. The
// embedded default is in-process; a distributed one (Redis) fits the same
// interface when several replicas share the work.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace mirsplan::server {

class JobQueue {
 public:
  virtual ~JobQueue() = default;
  // False when the queue is full or closed.
  virtual bool try_push(const std::string& plan_id) = 0;
  // Blocks until a job is there or the queue is closed (nullopt).
  virtual std::optional<std::string> pop() = 0;
  virtual bool remove(const std::string& plan_id) = 0;
  virtual std::size_t size() const = 0;
  // Wakes every pop(); returns what was still queued.
  virtual std::deque<std::string> close() = 0;
};

class InProcessQueue final : public JobQueue {
 public:
  explicit InProcessQueue(std::size_t limit) : limit_(limit) {}
  bool try_push(const std::string& plan_id) override;
  std::optional<std::string> pop() override;
  bool remove(const std::string& plan_id) override;
  std::size_t size() const override;
  std::deque<std::string> close() override;

 private:
  const std::size_t limit_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> jobs_;
  bool closed_ = false;
};

}  // namespace mirsplan::server

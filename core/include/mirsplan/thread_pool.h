// A worker pool (target mirsplan::thread_pool, apart from the threadless
// planning library): a fixed set of threads that run jobs (the server's plan
// jobs) and the tasks a running plan splits off (its parallel starts), so one
// pool is the only source of threads for planning. Hand it to plan() as the
// TaskRunner. A plan waiting for its tasks runs them itself when no thread is
// free, so a busy pool never deadlocks.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <mirsplan/task_runner.h>

namespace mirsplan {

// The machine's hardware threads, at least 1: the default pool size.
int hardware_threads();

class ThreadPool final : public TaskRunner {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool() override;  // join()
  // Finishes the queued jobs, then joins the threads; later posts run nowhere.
  void join();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int concurrency() const override { return static_cast<int>(threads_.size()); }
  // Runs task(0..count-1) on free pool threads and on the calling thread.
  // Tasks must not throw.
  void run(int count, const std::function<void(int)>& task) const override;
  // Queues a job for the next free thread.
  void post(std::function<void()> job) const;

 private:
  void loop() const;

  mutable std::mutex mutex_;
  mutable std::condition_variable ready_;
  mutable std::deque<std::function<void()>> jobs_;
  mutable bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace mirsplan

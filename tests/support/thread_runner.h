// A TaskRunner on plain threads, for tests of the parallel paths in core
// (the server's pool is tested on its own).
#pragma once

#include <atomic>
#include <thread>
#include <vector>

#include <mirsplan/task_runner.h>

namespace mirsplan::test {

class ThreadRunner final : public TaskRunner {
 public:
  explicit ThreadRunner(int threads) : threads_(threads) {}
  int concurrency() const override { return threads_; }
  void run(int count, const std::function<void(int)>& task) const override {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads_; ++t)
      pool.emplace_back([&] {
        for (int i = next++; i < count; i = next++) task(i);
      });
    for (auto& t : pool) t.join();
  }

 private:
  int threads_;
};

}  // namespace mirsplan::test

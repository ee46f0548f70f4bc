// The thread pool: every task once, nested runs, tasks on the other threads.
#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/thread_pool.h>

namespace mirsplan {
namespace {

TEST(ThreadPool, RunsEveryTaskOnceAndWaitsForThem) {
  const ThreadPool pool(3);
  EXPECT_EQ(pool.concurrency(), 3);
  std::vector<std::atomic<int>> ran(100);
  pool.run(100, [&](int i) { ++ran[i]; });
  for (const auto& r : ran) EXPECT_EQ(r.load(), 1);
  pool.run(0, [&](int) { ADD_FAILURE(); });
}

TEST(ThreadPool, APlanOnEveryThreadStillFinishesItsTasks) {
  // One thread, busy with a job that splits off tasks: the job runs them itself.
  const ThreadPool pool(1);
  std::promise<int> done;
  pool.post([&] {
    std::atomic<int> sum{0};
    pool.run(10, [&](int i) { sum += i; });
    done.set_value(sum);
  });
  auto result = done.get_future();
  ASSERT_EQ(result.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_EQ(result.get(), 45);
}

TEST(ThreadPool, TasksUseTheOtherThreads) {
  const ThreadPool pool(2);
  std::mutex m;
  std::set<std::thread::id> threads;
  std::atomic<int> waiting{0};
  // Each of two tasks waits until both have started, so they must run at once.
  pool.run(2, [&](int) {
    {
      std::lock_guard lock(m);
      threads.insert(std::this_thread::get_id());
    }
    ++waiting;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (waiting < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  });
  EXPECT_EQ(waiting.load(), 2);
  EXPECT_EQ(threads.size(), 2u);
}

}  // namespace
}  // namespace mirsplan

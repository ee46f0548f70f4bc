#include <algorithm>
#include <atomic>
#include <memory>

#include <mirsplan/thread_pool.h>

namespace mirsplan {
namespace {

// One run() call: its tasks are claimed by index, by whichever thread comes first.
struct Batch {
  Batch(int n, const std::function<void(int)>& t) : count(n), task(t) {}
  const int count;
  const std::function<void(int)>& task;
  std::atomic<int> next{0};
  int finished = 0;  // guarded by mutex
  std::mutex mutex;
  std::condition_variable all_done;

  void work() {
    int done = 0;
    for (int i = next++; i < count; i = next++, ++done) task(i);
    if (done == 0) return;
    std::lock_guard lock(mutex);
    finished += done;
    if (finished == count) all_done.notify_all();
  }
};

}  // namespace

int hardware_threads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { loop(); });
}

ThreadPool::~ThreadPool() { join(); }

void ThreadPool::join() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

void ThreadPool::post(std::function<void()> job) const {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  ready_.notify_one();
}

void ThreadPool::loop() const {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job();
  }
}

void ThreadPool::run(int count, const std::function<void(int)>& task) const {
  if (count <= 0) return;
  auto batch = std::make_shared<Batch>(count, task);
  const int helpers = std::min(count, concurrency()) - 1;
  {
    // At the front: a running plan's tasks go before plans still waiting.
    std::lock_guard lock(mutex_);
    for (int h = 0; h < helpers; ++h) jobs_.push_front([batch] { batch->work(); });
  }
  for (int h = 0; h < helpers; ++h) ready_.notify_one();
  batch->work();
  std::unique_lock lock(batch->mutex);
  batch->all_done.wait(lock, [&] { return batch->finished == count; });
}

}  // namespace mirsplan

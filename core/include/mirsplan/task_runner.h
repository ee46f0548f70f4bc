// How the core runs independent tasks in parallel without owning threads:
// the caller (a server worker, the CLI) hands in a runner backed by its own
// pool. Without one, tasks run one after another on the calling thread.
#pragma once

#include <functional>

namespace mirsplan {

class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  // How many tasks may run at once (>= 1).
  virtual int concurrency() const = 0;
  // Runs task(0) .. task(count-1), possibly in parallel, and returns when all
  // have finished. Tasks must not throw.
  virtual void run(int count, const std::function<void(int)>& task) const = 0;
};

// Runs every task on the calling thread, in order.
class SerialRunner final : public TaskRunner {
 public:
  int concurrency() const override { return 1; }
  void run(int count, const std::function<void(int)>& task) const override {
    for (int i = 0; i < count; ++i) task(i);
  }
};

}  // namespace mirsplan

// A cancellation flag handed to the planner by its caller (the CLI, a server
// worker). The core only reads it, once per cost evaluation.
#pragma once

#include <atomic>

namespace mirsplan {

class CancellationToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace mirsplan

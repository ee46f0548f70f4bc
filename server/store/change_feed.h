// Wake-ups for whoever waits on a plan (?wait=, an event stream) or on the
// queue (the dispatcher): this replica's own writes and, through the store's
// listener, other replicas'. A wake-up only says "look again": waiters read
// the store, and poll anyway, so a lost notification costs latency, not a result.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace mirsplan::server {

class ChangeFeed {
 public:
  using Clock = std::chrono::steady_clock;

  // Registers interest in a plan for the scope of a wait, so that changes of
  // plans nobody waits for cost nothing.
  class Watch {
   public:
    Watch(ChangeFeed& feed, std::string plan_id);
    ~Watch();
    Watch(const Watch&) = delete;
    Watch& operator=(const Watch&) = delete;
    // Until the plan changed since the last call (or the watch began), or `until`.
    void wait(Clock::time_point until);

   private:
    ChangeFeed& feed_;
    std::string id_;
    std::uint64_t seen_;
  };

  void plan_changed(const std::string& plan_id);
  void work_queued();
  // Until work was queued since the last call, or `until`; true when it was.
  bool wait_for_work(Clock::time_point until);
  void wake_all();  // shutdown: every waiter looks again

 private:
  struct Watched {
    int watchers = 0;
    std::uint64_t version = 0;
  };
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, Watched> watched_;
  std::uint64_t epoch_ = 0;  // wake_all()
  bool work_ = false;
};

}  // namespace mirsplan::server

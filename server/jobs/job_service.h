// Jobs, of two kinds (plans and port searches, api::JobKind): submission to
// the store's queue, the worker pool that claims and runs them on the shared
// core, leases and their heartbeat, progress, cancellation and waiting, on
// this replica or any other.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <mirsplan/api/resources.h>
#include <mirsplan/cancellation.h>
#include <mirsplan/planner.h>
#include <mirsplan/thread_pool.h>

#include "server/scenes/scene_registry.h"
#include "server/store/change_feed.h"
#include "server/store/store.h"

namespace mirsplan::server {

// A job (plan or port search) this replica has claimed and runs.
struct LiveJob {
  std::mutex mutex;
  api::PlanResource resource;  // under `mutex`
  CancellationToken cancel;
  // Serialises this plan's store writes (heartbeat and final), so the
  // heartbeat never writes after the final record.
  std::mutex write_mutex;
  bool written_final = false;           // under write_mutex
  std::atomic<bool> lease_lost{false};  // another attempt took over: write nothing more
  bool abandoned = false;  // given up to a store outage before it started (worker thread only)
  // A port search's end by the server's cap (steady_clock nanoseconds; 0: none):
  // the heartbeat cancels it past this, mid-batch, and marks it timed out.
  std::atomic<std::int64_t> deadline_ns{0};
  std::atomic<bool> timed_out{false};
};

struct JobServiceOptions {
  int workers = 1;
  double max_plan_seconds = 600;
  std::size_t queue_limit = 64;   // queued plans, across replicas
  long max_plans_per_token = 32;  // queued or running, across replicas; 0: no limit
  double lease_seconds = 30;
  int max_attempts = 3;
  std::string owner = "local";  // this replica's name in the leases it holds
};

class JobService {
 public:
  JobService(Store& store, SceneRegistry& scenes, JobServiceOptions options);
  ~JobService();

  // Connects the store's listener, frees leases a dead process left (SQLite)
  // and starts the dispatcher, the heartbeat and the workers.
  void start();

  enum class Submitted { ok, queue_full, token_full, shutting_down, scene_gone };
  // Stores the queued plan; any replica's worker may run it. token_full: the
  // token (auth.h's token_id; empty without auth) already has
  // max_plans_per_token plans queued or running. scene_gone: its scene was
  // deleted between the request's check and the insert.
  Submitted submit(const api::PlanResource& plan, const std::string& token_id = "");

  // The Plan JSON text: from this replica's live record, or the store's.
  std::optional<std::string> resource_text(const std::string& id);
  // Only from the live record: nullopt unless this replica runs the plan.
  std::optional<std::string> live_text(const std::string& id);

  enum class Cancelled { not_found, cancelling, finished };
  struct CancelOutcome {
    Cancelled kind;
    std::string resource;  // the Plan JSON text when cancelling
  };
  // A queued plan ends cancelled at once; a running one, on whichever
  // replica, within a heartbeat. `finished`: it had ended before.
  CancelOutcome cancel(const std::string& id);
  void cancel_scene(const std::string& scene_id);

  // Waits until the plan ends (or is gone) or `deadline`; true if it did.
  bool wait(const std::string& id, ChangeFeed::Clock::time_point deadline);
  // For an event stream: a watch on the plan, and how long to sleep on it at
  // most before reading the store again.
  std::unique_ptr<ChangeFeed::Watch> watch(const std::string& id);
  ChangeFeed::Clock::duration poll_interval() const;

  // Stop claiming plans; let running ones go on for `grace`, then cancel
  // them. Queued plans stay queued for another replica or the next start.
  void shutdown(std::chrono::duration<double> grace);
  bool accepting() const { return !stopping_; }
  bool workers_up() const { return running_workers_ > 0 || stopping_; }

  int workers() const { return options_.workers; }
  // The workers' pool, for other parallel work (an uploaded scene's hulls):
  // idle workers help, ahead of queued plans; when all are planning, the
  // caller runs the tasks itself. nullptr before start().
  const TaskRunner* runner() const { return pool_.get(); }
  int busy_workers() const { return busy_; }
  std::uint64_t cost_evaluations() const { return evaluations_; }

  struct Counters {
    std::uint64_t attempts, rescues, interrupted, renewals, leases_lost;
  };
  Counters counters() const;

 private:
  std::shared_ptr<LiveJob> live(const std::string& id);
  std::optional<StoredJob> claim_next();
  void dispatch_loop();
  void heartbeat_loop();
  void renew(LiveJob& plan);
  void work(const std::shared_ptr<LiveJob>& plan);
  std::shared_ptr<const Scene> scene_for(LiveJob& plan, const std::string& scene_id);
  void run(LiveJob& plan);
  // Caps the optimizer's time limit at --max-plan-seconds; returns the cap in ms.
  double cap_time_limit(OptimizerOptions& optimizer) const;
  // A port search's run (port_search_job.cpp): every candidate's plan, with
  // progress per batch; cancel, or the server's time cap, keeps the ports so far.
  void run_port_search(LiveJob& plan, const Scene& scene, const api::json& request_doc);
  void finish(const std::shared_ptr<LiveJob>& plan);
  void join_workers();

  Store& store_;
  SceneRegistry& scenes_;
  JobServiceOptions options_;
  ChangeFeed feed_;
  std::mutex live_mutex_;
  std::map<std::string, std::shared_ptr<LiveJob>> live_;
  // The workers: one pool runs the plans and the tasks each plan splits off.
  // The dispatcher claims a plan only when fewer than `workers` are in
  // flight, so queued plans stay claimable by other replicas.
  std::unique_ptr<ThreadPool> pool_;
  std::thread dispatcher_, heartbeat_;
  std::mutex slots_mutex_;
  std::condition_variable slot_free_;
  int in_flight_ = 0;  // under slots_mutex_
  std::mutex heartbeat_mutex_;
  std::condition_variable heartbeat_wake_;
  bool heartbeat_stop_ = false;  // under heartbeat_mutex_
  std::mutex join_mutex_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> running_workers_{0};
  std::atomic<int> busy_{0};
  std::atomic<std::uint64_t> evaluations_{0};
  std::atomic<std::uint64_t> attempts_{0}, rescues_{0}, interrupted_{0}, renewals_{0},
      leases_lost_{0};
};

}  // namespace mirsplan::server

// Plan jobs: submission, the worker pool that runs them on the shared core,
// progress, cancellation, waiting, and their records in the store.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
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

#include "server/job_queue.h"
#include "server/scene_registry.h"
#include "server/store.h"

namespace mirsplan::server {

// A plan that is queued or running (and, briefly, just finished).
struct LivePlan {
  std::mutex mutex;
  std::condition_variable changed;  // progress or status moved
  std::condition_variable ended;    // the plan finished (for ?wait=)
  std::uint64_t version = 0;
  api::PlanResource resource;  // under `mutex`
  PlanRequest request;         // as run; read-only once queued
  CancellationToken cancel;
  bool finished() const;  // call under `mutex`
};

struct PlanServiceOptions {
  int workers = 1;
  double max_plan_seconds = 600;
};

class PlanService {
 public:
  PlanService(Store& store, SceneRegistry& scenes, JobQueue& queue, PlanServiceOptions options);
  ~PlanService();

  // Marks plans the store still has as queued or running (the process died
  // under them) as failed: interrupted. Call once, before start().
  void recover_interrupted();
  void start();

  enum class Submitted { ok, queue_full, shutting_down };
  // The record is stored before it is queued, so a crash cannot lose it.
  Submitted submit(const std::shared_ptr<LivePlan>& plan);

  std::shared_ptr<LivePlan> live(const std::string& id);
  // The Plan JSON text: built from the live record, or the stored one.
  std::optional<std::string> resource_text(const std::string& id);

  enum class Cancelled { not_found, cancelling, finished };
  struct CancelOutcome {
    Cancelled kind;
    std::string resource;  // the Plan JSON text when cancelling
  };
  // `finished` only once the plan has left the live records, so that its
  // stored record can be removed without a worker writing it back.
  CancelOutcome cancel(const std::string& id);
  void cancel_scene(const std::string& scene_id);

  // Waits until the plan ends or `deadline`; true if it ended.
  bool wait(const std::shared_ptr<LivePlan>& plan, std::chrono::steady_clock::time_point deadline);

  // Stop taking plans; let running ones go on for `grace`, then cancel them.
  void shutdown(std::chrono::duration<double> grace);
  bool accepting() const { return !stopping_; }
  bool workers_up() const { return running_workers_ > 0 || stopping_; }

  std::size_t queue_depth() const { return queue_.size(); }
  int workers() const { return options_.workers; }
  // The workers' pool, for other parallel work (an uploaded scene's hulls):
  // idle workers help, ahead of queued plans; when all are planning, the
  // caller runs the tasks itself. nullptr before start().
  const TaskRunner* runner() const { return pool_.get(); }
  int busy_workers() const { return busy_; }
  std::uint64_t cost_evaluations() const { return evaluations_; }

 private:
  void dispatch_loop();
  void work(const std::string& id);
  void join_workers();
  void run(const std::shared_ptr<LivePlan>& plan);
  void persist(LivePlan& plan);  // under plan.mutex
  void finish(const std::shared_ptr<LivePlan>& plan);

  Store& store_;
  SceneRegistry& scenes_;
  JobQueue& queue_;
  PlanServiceOptions options_;
  std::mutex live_mutex_;
  std::map<std::string, std::shared_ptr<LivePlan>> live_;
  // The workers: one pool runs the plans and the tasks each plan splits off.
  // The dispatcher takes a job off the queue only when fewer than `workers`
  // plans are in flight, so a queued plan stays cancellable in the queue.
  std::unique_ptr<ThreadPool> pool_;
  std::thread dispatcher_;
  std::mutex slots_mutex_;
  std::condition_variable slot_free_;
  int in_flight_ = 0;  // under slots_mutex_
  std::mutex join_mutex_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> running_workers_{0};
  std::atomic<int> busy_{0};
  std::atomic<std::uint64_t> evaluations_{0};
};

}  // namespace mirsplan::server

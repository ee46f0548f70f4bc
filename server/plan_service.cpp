#include "server/plan_service.h"

#include <algorithm>

#include <mirsplan/api/documents.h>

#include "server/clock.h"
#include "server/log.h"

namespace mirsplan::server {

using api::PlanState;

bool LivePlan::finished() const { return api::is_final(resource.status); }

PlanService::PlanService(Store& store, SceneRegistry& scenes, JobQueue& queue,
                         PlanServiceOptions options)
    : store_(store), scenes_(scenes), queue_(queue), options_(options) {}

PlanService::~PlanService() { shutdown(std::chrono::seconds(0)); }

void PlanService::recover_interrupted() {
  for (StoredPlan& p : store_.unfinished_plans()) {
    api::json resource = api::parse_json_text(p.resource);
    resource["status"] = api::plan_state_name(PlanState::failed);
    resource["finished_at"] = now_rfc3339();
    resource["error"] = {{"reason", "interrupted"},
                         {"message", "the server stopped while this plan was " +
                                         std::string(api::plan_state_name(p.status))}};
    p.status = PlanState::failed;
    p.resource = resource.dump();
    store_.put_plan(p);
  }
}

void PlanService::start() {
  pool_ = std::make_unique<ThreadPool>(options_.workers);
  dispatcher_ = std::thread([this] { dispatch_loop(); });
}

void PlanService::persist(LivePlan& plan) {
  StoredPlan record{plan.resource.id, 0, plan.resource.scene_id, plan.resource.status,
                    api::plan_resource_to_json(plan.resource).dump()};
  store_.put_plan(record);
}

PlanService::Submitted PlanService::submit(const std::shared_ptr<LivePlan>& plan) {
  if (stopping_) return Submitted::shutting_down;
  const std::string id = plan->resource.id;
  // Held until the queued record is written: a worker that pops the plan at
  // once waits here before it marks it running. A refused plan leaves no record.
  std::lock_guard plan_lock(plan->mutex);
  {
    std::lock_guard lock(live_mutex_);
    live_[id] = plan;
  }
  if (!queue_.try_push(id)) {
    std::lock_guard lock(live_mutex_);
    live_.erase(id);
    log_job(id, "rejected", stopping_ ? "shutting down" : "queue full");
    return stopping_ ? Submitted::shutting_down : Submitted::queue_full;
  }
  persist(*plan);
  log_job(id, api::plan_state_name(PlanState::queued), "scene " + plan->resource.scene_id);
  return Submitted::ok;
}

std::shared_ptr<LivePlan> PlanService::live(const std::string& id) {
  std::lock_guard lock(live_mutex_);
  const auto it = live_.find(id);
  return it == live_.end() ? nullptr : it->second;
}

std::optional<std::string> PlanService::resource_text(const std::string& id) {
  if (const auto plan = live(id)) {
    std::lock_guard lock(plan->mutex);
    return api::plan_resource_to_json(plan->resource).dump();
  }
  if (auto stored = store_.get_plan(id)) return std::move(stored->resource);
  return std::nullopt;
}

PlanService::CancelOutcome PlanService::cancel(const std::string& id) {
  const auto plan = live(id);
  if (!plan) return {store_.get_plan(id) ? Cancelled::finished : Cancelled::not_found, {}};
  // While a plan is live its record may still be written, so it is never
  // reported finished (and removable) from here: removal waits until it is gone.
  bool was_queued = false;
  {
    std::lock_guard lock(plan->mutex);
    if (!plan->finished()) {
      plan->cancel.cancel();
      was_queued = plan->resource.status == PlanState::queued;
    }
  }
  // A queued plan ends now; a running one ends within one cost evaluation.
  if (was_queued && queue_.remove(id)) {
    {
      std::lock_guard lock(plan->mutex);
      plan->resource.status = PlanState::cancelled;
      plan->resource.finished_at = now_rfc3339();
    }
    finish(plan);
  }
  std::lock_guard lock(plan->mutex);
  return {Cancelled::cancelling, api::plan_resource_to_json(plan->resource).dump()};
}

void PlanService::cancel_scene(const std::string& scene_id) {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(live_mutex_);
    for (const auto& [id, plan] : live_)
      if (plan->resource.scene_id == scene_id) ids.push_back(id);
  }
  for (const std::string& id : ids) (void)cancel(id);
}

bool PlanService::wait(const std::shared_ptr<LivePlan>& plan,
                       std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(plan->mutex);
  return plan->ended.wait_until(lock, deadline, [&] { return plan->finished(); });
}

// Stores the final record, then lets go of the live one and wakes waiters.
void PlanService::finish(const std::shared_ptr<LivePlan>& plan) {
  std::string status, detail;
  {
    std::lock_guard lock(plan->mutex);
    try {
      persist(*plan);
    } catch (const std::exception& e) {
      log_error("plan " + plan->resource.id + ": cannot store its final record: " + e.what());
    }
    ++plan->version;
    status = api::plan_state_name(plan->resource.status);
    if (plan->resource.error)
      detail = plan->resource.error->reason + ": " + plan->resource.error->message;
    else if (plan->resource.result)
      detail = "cost " + std::to_string((*plan->resource.result)["cost"].get<double>());
  }
  log_job(plan->resource.id, status, detail);
  {
    std::lock_guard lock(live_mutex_);
    live_.erase(plan->resource.id);
  }
  plan->changed.notify_all();
  plan->ended.notify_all();
}

void PlanService::dispatch_loop() {
  ++running_workers_;
  for (;;) {
    {
      std::unique_lock lock(slots_mutex_);
      slot_free_.wait(lock, [this] { return in_flight_ < options_.workers || stopping_; });
    }
    const auto id = queue_.pop();  // nullopt once the queue is closed
    if (!id) break;
    {
      std::lock_guard lock(slots_mutex_);
      ++in_flight_;
    }
    // Busy from the pop on, so that shutdown waits for it: run() ends it
    // cancelled when it starts after the stop.
    ++busy_;
    pool_->post([this, id = *id] { work(id); });
  }
  --running_workers_;
}

void PlanService::work(const std::string& id) {
  // Frees the slot however the job ends, a failing store included.
  struct Release {
    PlanService& service;
    ~Release() {
      --service.busy_;
      {
        std::lock_guard lock(service.slots_mutex_);
        --service.in_flight_;
      }
      service.slot_free_.notify_one();
    }
  } release{*this};
  if (const auto plan = live(id)) {
    try {
      run(plan);
    } catch (const std::exception& e) {
      // A store failure must not take the process (and every plan) down.
      log_error("plan " + id + ": " + e.what());
      {
        std::lock_guard lock(plan->mutex);
        if (!plan->finished()) {
          plan->resource.status = PlanState::failed;
          plan->resource.finished_at = now_rfc3339();
          plan->resource.error = api::PlanError{"internal", e.what()};
        }
      }
      finish(plan);
    }
  }
}

void PlanService::run(const std::shared_ptr<LivePlan>& plan) {
  {
    std::unique_lock lock(plan->mutex);
    if (plan->resource.status != PlanState::queued) return;
    // DELETE came between the pop and here, or the server is stopping.
    if (plan->cancel.cancelled() || stopping_) {
      plan->resource.status = PlanState::cancelled;
      plan->resource.finished_at = now_rfc3339();
      lock.unlock();
      finish(plan);
      return;
    }
    plan->resource.status = PlanState::running;
    plan->resource.started_at = now_rfc3339();
    ++plan->version;
    persist(*plan);
  }
  log_job(plan->resource.id, api::plan_state_name(PlanState::running), "");
  plan->changed.notify_all();
  PlanRequest request = plan->request;
  // The server's cap bounds every plan's wall time, whatever the request says.
  const double cap_ms = options_.max_plan_seconds * 1000.0;
  request.optimizer.time_limit_ms =
      std::min(request.optimizer.time_limit_ms.value_or(cap_ms), cap_ms);
  long counted = 0;
  RunControl callbacks;
  callbacks.cancel = &plan->cancel;
  callbacks.runner = pool_.get();  // idle workers take this plan's parallel starts
  callbacks.progress = [&](const Progress& p) {
    evaluations_ += static_cast<std::uint64_t>(p.evaluations - counted);
    counted = p.evaluations;
    {
      std::lock_guard lock(plan->mutex);
      plan->resource.progress = {p.evaluations, p.best_cost, p.restarts, p.elapsed_ms};
      ++plan->version;
    }
    plan->changed.notify_all();
  };
  std::optional<PlanResult> result;
  std::optional<api::PlanError> error;
  std::shared_ptr<const Scene> scene;
  try {
    scene = scenes_.get(plan->resource.scene_id);
    if (!scene) {
      error = api::PlanError{"scene_deleted", "the scene was deleted before the plan started"};
    } else {
      result = mirsplan::plan(*scene, request, callbacks);
    }
  } catch (const std::exception& e) {
    error = api::PlanError{"internal", e.what()};
  }
  {
    std::lock_guard lock(plan->mutex);
    plan->resource.finished_at = now_rfc3339();
    if (result) {
      plan->resource.status =
          result->status == PlanStatus::cancelled ? PlanState::cancelled : PlanState::succeeded;
      plan->resource.result = api::plan_result_to_json(*result, *scene);
      plan->resource.progress = {result->evaluations, result->cost, result->restarts,
                                 result->elapsed_ms};
    } else {
      plan->resource.status = PlanState::failed;
      plan->resource.error = error;
    }
  }
  finish(plan);
}

void PlanService::shutdown(std::chrono::duration<double> grace) {
  if (stopping_.exchange(true)) {
    join_workers();
    return;
  }
  {
    // Under the dispatcher's mutex, so it cannot miss the wake-up between its test and its wait.
    std::lock_guard lock(slots_mutex_);
  }
  slot_free_.notify_all();
  // Plans still waiting will not run: they end cancelled, with no result.
  for (const std::string& id : queue_.close()) {
    if (const auto plan = live(id)) {
      {
        std::lock_guard lock(plan->mutex);
        plan->cancel.cancel();
        plan->resource.status = PlanState::cancelled;
        plan->resource.finished_at = now_rfc3339();
      }
      finish(plan);
    }
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(grace);
  while (busy_ > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  {
    // Out of grace: cancel what still runs; each keeps its best-so-far result.
    std::lock_guard lock(live_mutex_);
    for (const auto& [id, plan] : live_) plan->cancel.cancel();
  }
  join_workers();
}

void PlanService::join_workers() {
  std::lock_guard lock(join_mutex_);
  if (dispatcher_.joinable()) dispatcher_.join();
  if (pool_) pool_->join();  // runs what was handed to it (cancelled by now), then joins
}

}  // namespace mirsplan::server

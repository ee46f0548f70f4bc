// The request side of the job service: submit, read, cancel, wait, stop.
// The worker side (claims, leases, runs) is in job_worker.cpp.
#include "server/jobs/job_service.h"

#include <algorithm>

#include <mirsplan/api/documents.h>

#include "server/process/clock.h"
#include "server/process/log.h"

namespace mirsplan::server {

using api::PlanState;

JobService::JobService(Store& store, SceneRegistry& scenes, JobServiceOptions options)
    : store_(store), scenes_(scenes), options_(std::move(options)) {}

JobService::~JobService() { shutdown(std::chrono::seconds(0)); }

void JobService::start() {
  store_.set_change_listener([this](const std::string& id, bool queued) {
    feed_.plan_changed(id);
    if (queued) feed_.work_queued();
  });
  store_.release_all_leases();
  pool_ = std::make_unique<ThreadPool>(options_.workers);
  heartbeat_ = std::thread([this] { heartbeat_loop(); });
  dispatcher_ = std::thread([this] { dispatch_loop(); });
}

JobService::Submitted JobService::submit(const api::PlanResource& plan,
                                         const std::string& token_id) {
  if (stopping_) return Submitted::shutting_down;
  if (store_.queued_count() >= static_cast<long>(options_.queue_limit)) {
    log_job(plan.id, "rejected", "queue full");
    return Submitted::queue_full;
  }
  // Checked, then inserted: concurrent submissions with one token may pass
  // the limit by their number, never by more.
  if (!token_id.empty() && options_.max_plans_per_token > 0 &&
      store_.unfinished_count(token_id) >= options_.max_plans_per_token) {
    log_job(plan.id, "rejected", "token " + token_id + " has its plans queued or running");
    return Submitted::token_full;
  }
  StoredJob record{
      plan.id, 0,     plan.scene_id, PlanState::queued, api::plan_resource_to_json(plan).dump(),
      0,       false, token_id,      plan.kind};
  if (!store_.insert_job(record)) {
    log_job(plan.id, "rejected", "its scene was deleted meanwhile");
    return Submitted::scene_gone;
  }
  feed_.work_queued();
  log_job(plan.id, api::plan_state_name(PlanState::queued), "scene " + plan.scene_id);
  return Submitted::ok;
}

std::shared_ptr<LiveJob> JobService::live(const std::string& id) {
  std::lock_guard lock(live_mutex_);
  const auto it = live_.find(id);
  return it == live_.end() ? nullptr : it->second;
}

std::optional<std::string> JobService::live_text(const std::string& id) {
  const auto plan = live(id);
  if (!plan) return std::nullopt;
  std::lock_guard lock(plan->mutex);
  return api::plan_resource_to_json(plan->resource).dump();
}

std::optional<std::string> JobService::resource_text(const std::string& id) {
  if (auto text = live_text(id)) return text;
  if (auto stored = store_.get_job(id)) return std::move(stored->resource);
  return std::nullopt;
}

JobService::CancelOutcome JobService::cancel(const std::string& id) {
  // Each pass reads the row and acts on what it saw; a pass loses only to a
  // concurrent claim or end, and the next one sees what that made of it.
  for (int pass = 0; pass < 3; ++pass) {
    auto stored = store_.get_job(id);
    if (!stored) return {Cancelled::not_found, {}};
    if (api::is_final(stored->status)) return {Cancelled::finished, {}};
    if (stored->status == PlanState::queued) {
      api::PlanResource r = api::plan_resource_from_json(api::parse_json_text(stored->resource));
      r.status = PlanState::cancelled;
      r.finished_at = now_rfc3339();
      stored->status = r.status;
      stored->resource = api::plan_resource_to_json(r).dump();
      if (store_.update_job(*stored, PlanState::queued, 0)) {
        feed_.plan_changed(id);
        log_job(id, api::plan_state_name(PlanState::cancelled), "in the queue");
        return {Cancelled::cancelling, std::move(stored->resource)};
      }
      continue;
    }
    if (store_.request_cancel(id)) {
      // Here at once; on another replica at its next heartbeat.
      if (const auto plan = live(id)) plan->cancel.cancel();
      auto text = resource_text(id);
      if (!text) return {Cancelled::not_found, {}};
      return {Cancelled::cancelling, std::move(*text)};
    }
  }
  auto text = resource_text(id);
  if (!text) return {Cancelled::not_found, {}};
  return {Cancelled::cancelling, std::move(*text)};
}

void JobService::cancel_scene(const std::string& scene_id) {
  for (const StoredJob& p : store_.unfinished_jobs())
    if (p.scene_id == scene_id) (void)cancel(p.id);
}

ChangeFeed::Clock::duration JobService::poll_interval() const {
  // Pushed changes make polling a fallback; without them it is the only path.
  return store_.changes_are_pushed() ? std::chrono::milliseconds(1000)
                                     : std::chrono::milliseconds(250);
}

std::unique_ptr<ChangeFeed::Watch> JobService::watch(const std::string& id) {
  return std::make_unique<ChangeFeed::Watch>(feed_, id);
}

bool JobService::wait(const std::string& id, ChangeFeed::Clock::time_point deadline) {
  ChangeFeed::Watch watch(feed_, id);
  for (;;) {
    try {
      // A plan running here has ended once finish() stored its end and let go
      // of it; then every replica reads the end from the store.
      if (!live(id)) {
        const auto stored = store_.get_job(id);
        if (!stored || api::is_final(stored->status)) return true;
      }
    } catch (const StoreUnavailable&) {
      // The plan was accepted; it will end once the database is back.
    }
    const auto now = ChangeFeed::Clock::now();
    if (now >= deadline || stopping_) return false;
    watch.wait(std::min(deadline, now + poll_interval()));
  }
}

void JobService::shutdown(std::chrono::duration<double> grace) {
  if (stopping_.exchange(true)) {
    join_workers();
    return;
  }
  {
    // Under the dispatcher's mutex, so it cannot miss the wake-up between its test and its wait.
    std::lock_guard lock(slots_mutex_);
  }
  slot_free_.notify_all();
  feed_.wake_all();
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

void JobService::join_workers() {
  std::lock_guard lock(join_mutex_);
  if (dispatcher_.joinable()) dispatcher_.join();
  if (pool_) pool_->join();  // runs what was handed to it (cancelled by now), then joins
  {
    std::lock_guard lock(heartbeat_mutex_);
    heartbeat_stop_ = true;
  }
  heartbeat_wake_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();  // the last final writes have renewed nothing
  store_.set_change_listener(nullptr);
}

JobService::Counters JobService::counters() const {
  return {attempts_, rescues_, interrupted_, renewals_, leases_lost_};
}

}  // namespace mirsplan::server

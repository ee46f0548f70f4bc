// The worker side of the job service: the dispatcher claims jobs from the
// store's queue when a worker is free, the heartbeat renews their leases
// (and carries progress and cancel requests), and each worker runs one plan
// and writes its end, fenced by its attempt number.
#include <algorithm>

#include <mirsplan/api/documents.h>

#include "server/jobs/job_service.h"
#include "server/jobs/worker_priority.h"
#include "server/process/clock.h"
#include "server/process/log.h"

namespace mirsplan::server {

using api::PlanState;

namespace {

StoredJob record_of(const api::PlanResource& r) {
  return {r.id,       0,     r.scene_id, r.status, api::plan_resource_to_json(r).dump(),
          r.attempts, false, {},         r.kind};
}

// How long a claimed plan's lease may go unrenewed before another replica
// takes it: the heartbeat renews it far more often than that.
std::chrono::milliseconds heartbeat_interval(double lease_seconds) {
  return std::chrono::milliseconds(
      std::clamp(static_cast<long>(lease_seconds * 1000 / 3), 50L, 500L));
}

// The log's word on a result: a plan's cost; a port search's best port.
std::string result_summary(api::JobKind kind, const api::json& result) {
  if (kind == api::JobKind::plan) return "cost " + std::to_string(result.at("cost").get<double>());
  const api::json& ports = result.at("ports");
  std::string text =
      std::to_string(result.at("counts").at("planned").get<int>()) + " ports planned";
  if (!ports.empty())
    text += ", the best at cost " + std::to_string(ports.front().at("cost").get<double>());
  return text;
}

}  // namespace

std::optional<StoredJob> JobService::claim_next() {
  bool rescue = false;
  const auto claimed = store_.claim(options_.owner, options_.lease_seconds, [&](StoredJob& p) {
    api::PlanResource r = api::plan_resource_from_json(api::parse_json_text(p.resource));
    rescue = p.status == PlanState::running;  // its lease lapsed: its replica is gone
    if (p.cancel_requested) {
      // DELETE reached it while it ran on a replica that then died.
      r.status = PlanState::cancelled;
      r.finished_at = now_rfc3339();
    } else if (p.attempt >= options_.max_attempts) {
      r.status = PlanState::failed;
      r.finished_at = now_rfc3339();
      r.error = api::PlanError{"interrupted",
                               "the plan was started " + std::to_string(p.attempt) +
                                   " times and each time its server stopped before it ended"};
    } else {
      // From the start: plans are deterministic, so a re-run gives the same result.
      r.status = PlanState::running;
      r.attempts = ++p.attempt;
      r.started_at = now_rfc3339();
      r.progress = {};
    }
    p.status = r.status;
    p.resource = api::plan_resource_to_json(r).dump();
  });
  if (!claimed) return std::nullopt;
  feed_.plan_changed(claimed->id);
  if (claimed->status == PlanState::running) {
    ++attempts_;
    if (rescue) ++rescues_;
    log_job(
        claimed->id, api::plan_state_name(PlanState::running),
        "attempt " + std::to_string(claimed->attempt) + (rescue ? ", its lease had lapsed" : ""));
  } else {
    if (claimed->status == PlanState::failed) ++interrupted_;
    log_job(claimed->id, api::plan_state_name(claimed->status),
            claimed->status == PlanState::failed ? "out of attempts" : "cancel requested");
  }
  return claimed;
}

void JobService::dispatch_loop() {
  ++running_workers_;
  bool store_down = false;  // log an outage once, and its end once
  while (!stopping_) {
    {
      std::unique_lock lock(slots_mutex_);
      slot_free_.wait(lock, [this] { return in_flight_ < options_.workers || stopping_; });
    }
    if (stopping_) break;
    std::optional<StoredJob> claimed;
    try {
      claimed = claim_next();
      if (store_down) log_info("the store answers again; claiming plans");
      store_down = false;
    } catch (const std::exception& e) {
      if (!store_down) log_error(std::string("cannot claim plans: ") + e.what());
      store_down = true;
      feed_.wait_for_work(ChangeFeed::Clock::now() + std::chrono::seconds(1));
      continue;
    }
    if (!claimed) {
      feed_.wait_for_work(ChangeFeed::Clock::now() + poll_interval());
      continue;
    }
    if (claimed->status != PlanState::running) continue;  // it ended at the claim
    auto plan = std::make_shared<LiveJob>();
    try {
      plan->resource = api::plan_resource_from_json(api::parse_json_text(claimed->resource));
    } catch (const std::exception& e) {
      log_error("plan " + claimed->id + ": " + e.what());
      continue;  // its lease lapses; after max_attempts it ends interrupted
    }
    {
      std::lock_guard lock(live_mutex_);
      live_[claimed->id] = plan;
    }
    {
      std::lock_guard lock(slots_mutex_);
      ++in_flight_;
    }
    // Busy from the claim on, so that shutdown waits for it.
    ++busy_;
    pool_->post([this, plan] { work(plan); });
  }
  --running_workers_;
}

void JobService::heartbeat_loop() {
  const auto interval = heartbeat_interval(options_.lease_seconds);
  std::unique_lock lock(heartbeat_mutex_);
  while (!heartbeat_wake_.wait_for(lock, interval, [this] { return heartbeat_stop_; })) {
    lock.unlock();
    std::vector<std::shared_ptr<LiveJob>> plans;
    {
      std::lock_guard live_lock(live_mutex_);
      for (const auto& [id, plan] : live_) plans.push_back(plan);
    }
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    for (const auto& plan : plans) {
      const std::int64_t deadline = plan->deadline_ns;
      // Past a port search's cap, unless a client's cancel came first.
      if (deadline != 0 && now > deadline && !plan->cancel.cancelled() &&
          !plan->timed_out.exchange(true))
        plan->cancel.cancel();
      renew(*plan);
    }
    lock.lock();
  }
}

// Writes the plan's progress and renews its lease; learns of a cancel
// requested on any replica, and of a lease another attempt has taken.
void JobService::renew(LiveJob& plan) {
  // Busy: finish() is writing the end (and may be waiting for the store);
  // the other plans' beats must not wait behind it.
  std::unique_lock write_lock(plan.write_mutex, std::try_to_lock);
  if (!write_lock || plan.written_final || plan.lease_lost) return;
  StoredJob record;
  {
    std::lock_guard lock(plan.mutex);
    if (api::is_final(plan.resource.status)) return;  // finish() writes it
    record = record_of(plan.resource);
  }
  std::optional<bool> cancel;
  try {
    cancel = store_.update_job(record, PlanState::running, options_.lease_seconds);
  } catch (const std::exception&) {
    return;  // the store is away: the lease holds until it lapses, and the next beat retries
  }
  if (!cancel) {
    plan.lease_lost = true;
    plan.cancel.cancel();
    ++leases_lost_;
    log_error("plan " + record.id + ": attempt " + std::to_string(record.attempt) +
              " lost its lease to a later attempt; stopping it, its result will not be written");
    return;
  }
  ++renewals_;
  if (*cancel) plan.cancel.cancel();
}

void JobService::work(const std::shared_ptr<LiveJob>& plan) {
  lower_worker_priority();
  // Frees the slot however the job ends, a failing store included.
  struct Release {
    JobService& service;
    ~Release() {
      --service.busy_;
      {
        std::lock_guard lock(service.slots_mutex_);
        --service.in_flight_;
      }
      service.slot_free_.notify_one();
    }
  } release{*this};
  try {
    run(*plan);
  } catch (const StoreUnavailable& e) {
    // Not the plan's fault: write nothing, let the lease lapse, and another
    // claim (here or on another replica) runs it once the store is back.
    log_error("plan " + plan->resource.id + ": the store is away before it could start (" +
              e.what() + "); it will run again when its lease lapses");
    plan->abandoned = true;
    plan->lease_lost = true;  // and the heartbeat stops renewing it
  } catch (const std::exception& e) {
    log_error("plan " + plan->resource.id + ": " + e.what());
    std::lock_guard lock(plan->mutex);
    plan->resource.status = PlanState::failed;
    plan->resource.finished_at = now_rfc3339();
    plan->resource.result.reset();
    plan->resource.error = api::PlanError{"internal", e.what()};
  }
  finish(plan);
}

// The plan's scene, waiting out a store that is away for up to half the lease
// (a claimed plan must not fail for an outage); past that StoreUnavailable
// goes up and work() lets the lease lapse, so the plan runs again later.
std::shared_ptr<const Scene> JobService::scene_for(LiveJob& plan, const std::string& scene_id) {
  const auto give_up = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<long>(options_.lease_seconds * 500));
  for (;;) {
    try {
      return scenes_.get(scene_id);
    } catch (const StoreUnavailable&) {
      if (std::chrono::steady_clock::now() >= give_up || plan.cancel.cancelled()) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
  }
}

// The server's cap bounds every plan's wall time, whatever the request says.
double JobService::cap_time_limit(OptimizerOptions& optimizer) const {
  const double cap_ms = options_.max_plan_seconds * 1000.0;
  optimizer.time_limit_ms = std::min(optimizer.time_limit_ms.value_or(cap_ms), cap_ms);
  return cap_ms;
}

void JobService::run(LiveJob& plan) {
  std::string id, scene_id;
  api::JobKind kind;
  api::json request_doc;
  {
    std::lock_guard lock(plan.mutex);
    id = plan.resource.id;
    scene_id = plan.resource.scene_id;
    kind = plan.resource.kind;
    request_doc = plan.resource.request;
  }
  const auto end = [&](PlanState status, std::optional<api::PlanError> error) {
    std::lock_guard lock(plan.mutex);
    plan.resource.status = status;
    plan.resource.finished_at = now_rfc3339();
    plan.resource.error = std::move(error);
  };
  const std::shared_ptr<const Scene> scene = scene_for(plan, scene_id);
  // A plan is stored only while its scene is (insert_job), so a scene gone
  // now was deleted, and the deletion cancelled this plan: the heartbeat may
  // not have brought that cancel here yet (found by tests/soak).
  if (!scene || plan.cancel.cancelled()) return end(PlanState::cancelled, std::nullopt);
  if (kind == api::JobKind::port_search) return run_port_search(plan, *scene, request_doc);
  // The request as stored: every replica, and every attempt, runs the same one.
  PlanRequest request = api::parse_plan_request(request_doc, *scene, {});
  cap_time_limit(request.optimizer);
  long counted = 0;
  RunControl callbacks;
  callbacks.cancel = &plan.cancel;
  callbacks.runner = pool_.get();  // idle workers take this plan's parallel starts
  callbacks.progress = [&](const Progress& p) {
    evaluations_ += static_cast<std::uint64_t>(p.evaluations - counted);
    counted = p.evaluations;
    {
      std::lock_guard lock(plan.mutex);
      plan.resource.progress = {p.evaluations, p.best_cost, p.restarts, p.elapsed_ms};
    }
    feed_.plan_changed(id);
  };
  const PlanResult result = mirsplan::plan(*scene, request, callbacks);
  std::lock_guard lock(plan.mutex);
  plan.resource.finished_at = now_rfc3339();
  plan.resource.status =
      result.status == PlanStatus::cancelled ? PlanState::cancelled : PlanState::succeeded;
  plan.resource.result = api::plan_result_to_json(result, *scene);
  plan.resource.progress = {result.evaluations, result.cost, result.restarts, result.elapsed_ms};
}

// Writes the final record, fenced, then lets go of the live one. A store
// that is away is retried for as long as the lease would hold; past that
// another replica re-runs the plan, so giving up loses nothing.
void JobService::finish(const std::shared_ptr<LiveJob>& plan) {
  StoredJob record;
  std::string detail;
  {
    std::lock_guard lock(plan->mutex);
    record = record_of(plan->resource);
    if (plan->resource.error)
      detail = plan->resource.error->reason + ": " + plan->resource.error->message;
    else if (plan->resource.result)
      try {
        detail = result_summary(plan->resource.kind, *plan->resource.result);
      } catch (const std::exception&) {
        detail = "a result";  // the log line must not stop the final write
      }
  }
  bool written = false;
  {
    std::lock_guard write_lock(plan->write_mutex);
    const auto give_up =
        std::chrono::steady_clock::now() +
        std::chrono::milliseconds(static_cast<long>(options_.lease_seconds * 1000));
    while (!plan->lease_lost) {
      try {
        if (store_.update_job(record, PlanState::running, 0)) {
          written = true;
        } else {
          plan->lease_lost = true;
          ++leases_lost_;
        }
        break;
      } catch (const StoreUnavailable& e) {
        if (std::chrono::steady_clock::now() >= give_up) {
          log_error("plan " + record.id + ": cannot store its end (" + e.what() +
                    "); its lease will lapse and it will be run again");
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
      } catch (const std::exception& e) {
        log_error("plan " + record.id + ": cannot store its end: " + e.what());
        break;
      }
    }
    plan->written_final = true;
  }
  if (written)
    log_job(record.id, api::plan_state_name(record.status), detail);
  else if (plan->lease_lost && !plan->abandoned)
    log_error("plan " + record.id + ": attempt " + std::to_string(record.attempt) +
              " ended after a later attempt took its lease; the fence refused its result");
  {
    std::lock_guard lock(live_mutex_);
    live_.erase(record.id);
  }
  feed_.plan_changed(record.id);
}

}  // namespace mirsplan::server

// A port search on the plan queue (issue 14): the worker side of a job whose
// request is a port search. It runs as a plan does (claim, lease, fence,
// heartbeat in job_worker.cpp); only what it computes and reports differs.
#include <chrono>
#include <cstdio>
#include <string>

#include <mirsplan/api/documents.h>
#include <mirsplan/port_search.h>

#include "server/jobs/job_service.h"
#include "server/process/clock.h"

namespace mirsplan::server {

using api::PlanState;

namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

void set_progress(api::PlanProgress& progress, const PortSearchProgress& p) {
  progress.candidates_done = p.done;
  progress.candidates_total = p.total;
  progress.best_cost = p.best_cost;
  progress.best_feasible = p.best_feasible;
  progress.elapsed_ms = p.elapsed_ms;
}

// The last progress, as the result has it: the cancelled candidates are not done.
PortSearchProgress final_progress(const PortSearchResult& result) {
  PortSearchProgress p;
  p.total = static_cast<int>(result.candidates.size());
  p.done = p.total - result.cancelled;
  if (!result.top.empty()) {
    p.best_cost = result.top.front().plan.objective;
    p.best_feasible = result.top.front().plan.feasible;
  }
  p.elapsed_ms = result.elapsed_ms;
  return p;
}

}  // namespace

void JobService::run_port_search(LiveJob& plan, const Scene& scene, const api::json& request_doc) {
  const std::string id = plan.resource.id;  // fixed once claimed
  // The request as stored: every replica, and every attempt, runs the same one.
  PortSearchRequest request = api::parse_port_search_request(request_doc, scene, {});
  // The server's cap bounds each plan and the whole search: a search holds
  // a worker as long as a plan may. The heartbeat cancels it at the cap, also
  // in the middle of a batch (heartbeat_loop).
  const double cap_ms = cap_time_limit(request.plan.optimizer);
  plan.deadline_ns = (std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double, std::milli>(cap_ms)))
                         .time_since_epoch()
                         .count();
  PortSearchControl control;
  control.cancel = &plan.cancel;
  control.runner = pool_.get();  // idle workers take plans of the batch
  long counted = 0;              // evaluations already in the replica's metric
  control.progress = [&](const PortSearchProgress& p) {
    evaluations_ += static_cast<std::uint64_t>(p.evaluations - counted);
    counted = p.evaluations;
    {
      std::lock_guard lock(plan.mutex);
      set_progress(plan.resource.progress, p);
    }
    feed_.plan_changed(id);
  };
  const PortSearchResult result = search_ports(scene, request, control);
  evaluations_ += static_cast<std::uint64_t>(result.evaluations - counted);
  plan.deadline_ns = 0;
  const bool timed_out = plan.timed_out && !plan.lease_lost;
  std::lock_guard lock(plan.mutex);
  plan.resource.finished_at = now_rfc3339();
  // Cancelled or out of time, the answer keeps the ports planned so far.
  plan.resource.result = api::port_search_result_to_json(result, request, scene);
  plan.resource.status = result.status != PlanStatus::cancelled ? PlanState::succeeded
                         : timed_out                            ? PlanState::failed
                                                                : PlanState::cancelled;
  if (timed_out && result.status == PlanStatus::cancelled)
    plan.resource.error = api::PlanError{
        "time_limit", "the search ran past the server's limit of " +
                          seconds_text(options_.max_plan_seconds) +
                          " s (--max-plan-seconds); result holds the ports planned by then"};
  set_progress(plan.resource.progress, final_progress(result));
}

}  // namespace mirsplan::server

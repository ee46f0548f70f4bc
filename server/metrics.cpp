#include "server/metrics.h"

#include <sstream>

#include "server/plan_service.h"
#include "server/store.h"

namespace mirsplan::server {

void Metrics::observe(const std::string& route, const std::string& method, int status,
                      double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, method, status}];
  Histogram& h = durations_[route];
  for (std::size_t i = 0; i < kBuckets.size(); ++i)
    if (seconds <= kBuckets[i]) ++h.buckets[i];
  ++h.count;
  h.sum += seconds;
}

std::string Metrics::render(PlanService& plans, Store& store) const {
  std::ostringstream out;
  out.precision(10);
  {
    std::lock_guard lock(mutex_);
    out << "# HELP mirsplan_http_requests_total HTTP requests by route pattern, method and "
           "status.\n"
           "# TYPE mirsplan_http_requests_total counter\n";
    for (const auto& [key, n] : requests_)
      out << "mirsplan_http_requests_total{route=\"" << std::get<0>(key) << "\",method=\""
          << std::get<1>(key) << "\",status=\"" << std::get<2>(key) << "\"} " << n << "\n";
    out << "# HELP mirsplan_http_request_duration_seconds Time to answer a request, by route "
           "pattern.\n"
           "# TYPE mirsplan_http_request_duration_seconds histogram\n";
    for (const auto& [route, h] : durations_) {
      for (std::size_t i = 0; i < kBuckets.size(); ++i)
        out << "mirsplan_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\""
            << kBuckets[i] << "\"} " << h.buckets[i] << "\n";
      out << "mirsplan_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\"+Inf\"} "
          << h.count << "\n";
      out << "mirsplan_http_request_duration_seconds_sum{route=\"" << route << "\"} " << h.sum
          << "\n";
      out << "mirsplan_http_request_duration_seconds_count{route=\"" << route << "\"} " << h.count
          << "\n";
    }
  }
  const auto counts = store.plan_counts();
  out << "# HELP mirsplan_plans Plans known to the store, by status.\n# TYPE mirsplan_plans "
         "gauge\n";
  for (const api::PlanState state : api::kPlanStates) {
    const auto it = counts.find(state);
    out << "mirsplan_plans{status=\"" << api::plan_state_name(state) << "\"} "
        << (it == counts.end() ? 0 : it->second) << "\n";
  }
  out << "# HELP mirsplan_queue_depth Plans waiting for a worker.\n# TYPE mirsplan_queue_depth "
         "gauge\n"
      << "mirsplan_queue_depth " << plans.queue_depth() << "\n"
      << "# HELP mirsplan_workers Planning threads.\n# TYPE mirsplan_workers gauge\n"
      << "mirsplan_workers " << plans.workers() << "\n"
      << "# HELP mirsplan_workers_busy Planning threads running a plan.\n# TYPE "
         "mirsplan_workers_busy gauge\n"
      << "mirsplan_workers_busy " << plans.busy_workers() << "\n"
      << "# HELP mirsplan_cost_evaluations_total Cost evaluations G done by all plans.\n"
         "# TYPE mirsplan_cost_evaluations_total counter\n"
      << "mirsplan_cost_evaluations_total " << plans.cost_evaluations() << "\n";
  return out.str();
}

}  // namespace mirsplan::server

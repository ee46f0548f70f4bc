#include "server/process/metrics.h"

#include <sstream>

#include "server/http/connections.h"
#include "server/jobs/job_service.h"
#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

namespace mirsplan::server {

void Metrics::observe(const std::string& route, const std::string& method, int status,
                      double seconds) {
  {
    std::lock_guard lock(mutex_);
    ++requests_[{route, method, status}];
  }
  durations_.observe(route, seconds);
}

namespace {

void counter(std::ostream& out, const char* name, const char* help, std::uint64_t value) {
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " counter\n"
      << name << " " << value << "\n";
}

void gauge(std::ostream& out, const char* name, const char* help, long value) {
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " gauge\n"
      << name << " " << value << "\n";
}

// The HTTP connections and their threads (connections.h).
void render_connections(std::ostream& out, const Connections::Stats& http) {
  gauge(out, "mirsplan_http_threads", "Threads serving HTTP connections, one connection each.",
        static_cast<long>(http.threads));
  out << "# HELP mirsplan_http_connections Open HTTP connections: busy (a request read, its "
         "answer not yet written), idle (kept alive between requests) and waiting (accepted, "
         "no thread free yet).\n"
         "# TYPE mirsplan_http_connections gauge\n"
      << "mirsplan_http_connections{state=\"busy\"} " << http.busy << "\n"
      << "mirsplan_http_connections{state=\"idle\"} "
      << (http.open > http.busy ? http.open - http.busy : 0) << "\n"
      << "mirsplan_http_connections{state=\"waiting\"} " << http.waiting << "\n";
  out << "# HELP mirsplan_http_idle_connections_closed_total Idle kept-alive connections the "
         "server closed before their timeout: for a connection that found every thread taken "
         "(room), or at SIGTERM (shutdown).\n"
         "# TYPE mirsplan_http_idle_connections_closed_total counter\n"
      << "mirsplan_http_idle_connections_closed_total{reason=\"room\"} " << http.closed_for_room
      << "\n"
      << "mirsplan_http_idle_connections_closed_total{reason=\"shutdown\"} "
      << http.closed_for_shutdown << "\n";
}

// Jobs by kind and status, and the queue they wait in.
void render_job_counts(std::ostream& out, const JobCounts& counts) {
  out << "# HELP mirsplan_plans Jobs known to the store, by kind (plan, port_search) and "
         "status.\n"
         "# TYPE mirsplan_plans gauge\n";
  long queued = 0;
  for (const api::JobKind kind : {api::JobKind::plan, api::JobKind::port_search}) {
    for (const api::PlanState state : api::kPlanStates) {
      const auto it = counts.find({kind, state});
      const long n = it == counts.end() ? 0 : it->second;
      out << "mirsplan_plans{kind=\"" << api::job_kind_name(kind) << "\",status=\""
          << api::plan_state_name(state) << "\"} " << n << "\n";
      if (state == api::PlanState::queued) queued += n;
    }
  }
  gauge(out, "mirsplan_queue_depth",
        "Jobs (plans and port searches) waiting for a worker (on "
        "any replica).",
        queued);
}

void render_scene_cache(std::ostream& out, const SceneCacheStats& cache) {
  gauge(out, "mirsplan_scene_cache_bytes", "Bytes of built scenes in the cache.",
        static_cast<long>(cache.bytes));
  gauge(out, "mirsplan_scene_cache_limit_bytes", "The cache's limit (--scene-cache-mb).",
        static_cast<long>(cache.limit_bytes));
  gauge(out, "mirsplan_scene_cache_scenes", "Built scenes in the cache.",
        static_cast<long>(cache.scenes));
  counter(out, "mirsplan_scene_cache_hits_total", "Requests for a scene the cache held.",
          cache.hits);
  counter(out, "mirsplan_scene_cache_rebuilds_total",
          "Scenes rebuilt from the store (evicted, from before a restart, or another replica's).",
          cache.rebuilds);
  counter(out, "mirsplan_scene_cache_evictions_total",
          "Scenes evicted, least recently used first, to stay under the limit.", cache.evictions);
}

}  // namespace

std::string Metrics::render(JobService& jobs, Store& store, const SceneRegistry& scenes,
                            const Connections& connections) const {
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
  }
  durations_.render(out, "mirsplan_http_request_duration_seconds", "route",
                    "Time to answer a request, by route pattern.");
  render_connections(out, connections.stats());
  render_job_counts(out, store.job_counts());
  render_scene_cache(out, scenes.stats());
  gauge(out, "mirsplan_workers", "Planning threads.", jobs.workers());
  gauge(out, "mirsplan_workers_busy", "Planning threads running a job.", jobs.busy_workers());
  counter(out, "mirsplan_cost_evaluations_total",
          "Cost evaluations G done by this replica's plans and port searches.",
          jobs.cost_evaluations());
  const JobService::Counters c = jobs.counters();
  counter(out, "mirsplan_plan_attempts_total",
          "Jobs this replica claimed and started (a re-run counts again).", c.attempts);
  counter(out, "mirsplan_plan_rescues_total",
          "Claims of a job whose lease had lapsed (its replica died or stalled).", c.rescues);
  counter(out, "mirsplan_plans_interrupted_total",
          "Jobs this replica ended failed: interrupted, out of attempts.", c.interrupted);
  counter(out, "mirsplan_lease_renewals_total", "Lease renewals (heartbeats) that held.",
          c.renewals);
  counter(out, "mirsplan_leases_lost_total",
          "Running jobs whose lease another attempt had taken; their writes were refused.",
          c.leases_lost);
  gauge(out, "mirsplan_database_push", "1 while other replicas' changes are pushed (LISTEN).",
        store.changes_are_pushed() ? 1 : 0);
  store.latency().render(
      out, "mirsplan_database_seconds", "operation",
      std::string("Round trips to the store (") + store.backend() + "), by operation.");
  return out.str();
}

}  // namespace mirsplan::server

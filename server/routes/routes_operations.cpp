// Operations: liveness, readiness, metrics and the API description.
#include "server/http/http_support.h"
#include "server/http/openapi_text.h"

namespace mirsplan::server {

std::vector<Route> operation_routes(Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  return {
      {"/healthz",
       "/healthz",
       {{"GET",
         [](R, W res) {
           send_json(res, 200, api::json{{"status", "ok"}});
         }}}},
      {"/readyz",
       "/readyz",
       {{"GET",
         [&s](R, W res) {
           api::json reasons = api::json::array();
           if (!s.jobs.accepting()) reasons.push_back("shutting down");
           if (!s.jobs.workers_up()) reasons.push_back("no worker is running");
           try {
             s.store.job_counts();  // the store answers
           } catch (const std::exception& e) {
             reasons.push_back(std::string("store: ") + e.what());
           }
           if (reasons.empty()) return send_json(res, 200, api::json{{"status", "ready"}});
           send_json(res, 503, api::json{{"status", "not ready"}, {"reasons", reasons}});
         }}}},
      {"/metrics",
       "/metrics",
       {{"GET",
         [&s](R, W res) {
           set_body(res, s.metrics.render(s.jobs, s.store, s.scenes, s.connections),
                    "text/plain; version=0.0.4; charset=utf-8");
         }}}},
      {"/openapi.yaml",
       "/openapi.yaml",
       {{"GET", [](R, W res) { set_body(res, openapi_text(), "application/yaml"); }}}},
  };
}

}  // namespace mirsplan::server

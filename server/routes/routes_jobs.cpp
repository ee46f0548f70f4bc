// The jobs on the plan queue, /v1/plans and /v1/port-searches (issue 14):
// submit (optionally waiting), list, read, cancel or remove, and the
// server-sent event stream of a job's progress. The two kinds share every
// route but the reading of their request.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include <mirsplan/api/resources.h>

#include "server/http/http_support.h"
#include "server/process/clock.h"
#include "server/store/ids.h"

namespace mirsplan::server {
namespace {

// What tells the two kinds of job apart on the wire.
struct JobRoutes {
  api::JobKind kind;
  const char* collection;  // "/v1/plans"
  const char* id_prefix;   // "pl_"
  const char* noun;        // "plan", in messages
  // The request as run, from the body (its scene already found).
  api::json (*request_as_run)(const api::json& doc, const Scene& scene);
};

api::json plan_as_run(const api::json& doc, const Scene& scene) {
  return api::plan_request_to_json(api::parse_plan_request(doc, scene, {"scene_id"}));
}

api::json port_search_as_run(const api::json& doc, const Scene& scene) {
  return api::port_search_request_to_json(api::parse_port_search_request(doc, scene, {"scene_id"}));
}

const JobRoutes kPlans{api::JobKind::plan, "/v1/plans", "pl_", "plan", plan_as_run};
const JobRoutes kPortSearches{api::JobKind::port_search, "/v1/port-searches", "ps_", "port search",
                              port_search_as_run};

// ?wait= calls and event streams each hold an HTTP thread (64 in the pool);
// past this many, /healthz and everything else would queue behind them.
constexpr int kMaxLongRequests = 48;
std::atomic<int> g_long_requests{0};

// A slot among the long-lived requests, released when it goes out of scope.
class LongRequestSlot {
 public:
  LongRequestSlot() : held_(++g_long_requests <= kMaxLongRequests) {
    if (!held_) --g_long_requests;
  }
  ~LongRequestSlot() {
    if (held_) --g_long_requests;
  }
  LongRequestSlot(const LongRequestSlot&) = delete;
  LongRequestSlot& operator=(const LongRequestSlot&) = delete;
  bool held() const { return held_; }

 private:
  bool held_;
};

void job_not_found(const JobRoutes& k, httplib::Response& res, const std::string& id) {
  send_problem(res, 404, "not-found", "Not found",
               std::string("no ") + k.noun + " with id '" + id + "'");
}

// ?wait=SECONDS: a non-negative number, capped by the server.
std::optional<double> wait_parameter(Services& s, const httplib::Request& req,
                                     httplib::Response& res) {
  if (!req.has_param("wait")) return 0.0;
  const std::string text = req.get_param_value("wait");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= 0) || !std::isfinite(value)) {
    send_problem(res, 400, "bad-request", "Bad query parameter",
                 "wait must be a number of seconds >= 0");
    return std::nullopt;
  }
  return std::min(value, s.config.max_wait_seconds);
}

void create_job(const JobRoutes& k, Services& s, const httplib::Request& req,
                httplib::Response& res) {
  const auto wait = wait_parameter(s, req, res);
  if (!wait) return;
  const auto doc = json_body(req, res);
  if (!doc) return;
  std::shared_ptr<const Scene> scene;
  std::string scene_id;
  if (!doc->is_object()) {
    return send_validation_problem(
        res, api::ValidationError(std::vector<api::FieldError>{{"", "must be an object"}}));
  }
  if (!doc->contains("scene_id") || !(*doc)["scene_id"].is_string()) {
    return send_validation_problem(
        res, api::ValidationError(std::vector<api::FieldError>{
                 {"/scene_id", "required: the id of an uploaded scene (a string)"}}));
  }
  scene_id = (*doc)["scene_id"].get<std::string>();
  scene = s.scenes.get(scene_id);
  if (!scene)
    return send_validation_problem(
        res,
        api::ValidationError(std::vector<api::FieldError>{{"/scene_id", "no scene with this id"}}));
  api::PlanResource plan;
  try {
    plan.request = k.request_as_run(*doc, *scene);
  } catch (const api::ValidationError& e) {
    return send_validation_problem(res, e);
  }
  const std::string id = random_id(k.id_prefix);
  plan.kind = k.kind;
  plan.id = id;
  plan.scene_id = scene_id;
  plan.status = api::PlanState::queued;
  plan.created_at = now_rfc3339();
  switch (s.jobs.submit(plan, current_request().token_id)) {
    case JobService::Submitted::queue_full:
      res.set_header("Retry-After", "5");
      return send_problem(res, 429, "queue-full", "Too many plans queued",
                          "the queue holds " + std::to_string(s.config.queue_limit) +
                              " plans and port searches; retry later");
    case JobService::Submitted::token_full:
      res.set_header("Retry-After", "5");
      return send_problem(res, 429, "token-limit", "Too many plans for this token",
                          "this token has " + std::to_string(s.config.max_plans_per_token) +
                              " plans and port searches queued or running"
                              " (--max-plans-per-token); retry later");
    case JobService::Submitted::shutting_down:
      return send_problem(res, 503, "shutting-down", "Shutting down", "the server is stopping");
    case JobService::Submitted::scene_gone:
      return send_problem(
          res, 409, "conflict", "Conflict",
          "scene '" + scene_id + "' was deleted while the " + k.noun + " was submitted");
    case JobService::Submitted::ok:
      break;
  }
  res.set_header("Location", std::string(k.collection) + "/" + id);
  // With every slot taken the call answers at once (202), as without wait.
  const LongRequestSlot slot;
  const bool ended =
      *wait > 0 && slot.held() &&
      s.jobs.wait(id, std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(*wait)));
  std::optional<std::string> text;
  try {
    text = s.jobs.resource_text(id);
  } catch (const StoreUnavailable&) {
    // It is stored and will run: a 503 would say nothing was changed. The
    // record as submitted tells the client where to look once the store is back.
    return send_json(res, 202, api::plan_resource_to_json(plan).dump());
  }
  // Another client may have removed it meanwhile (so it had ended): this
  // call still created it, so the answer is the record as submitted, as
  // without wait, not a 404 for the plan it just made (soak finding).
  if (!text) return send_json(res, 202, api::plan_resource_to_json(plan).dump());
  send_json(res, ended ? 200 : 202, *text);
}

void list_jobs(const JobRoutes& k, Services& s, const httplib::Request& req,
               httplib::Response& res) {
  const auto limit = integer_parameter(req, res, "limit", 50, 1, 200);
  if (!limit) return;
  const auto before =
      integer_parameter(req, res, "page_token", 0, 1, std::numeric_limits<long>::max());
  if (!before) return;
  JobFilter filter;
  filter.kind = k.kind;
  if (req.has_param("scene_id")) filter.scene_id = req.get_param_value("scene_id");
  if (req.has_param("status")) {
    filter.status = api::parse_plan_state(req.get_param_value("status"));
    if (!filter.status) {
      std::string names;  // the states themselves, so the message cannot drift from them
      for (const api::PlanState state : api::kPlanStates)
        names += (names.empty() ? "" : ", ") + std::string(api::plan_state_name(state));
      return send_problem(res, 400, "bad-request", "Bad query parameter",
                          "status must be one of " + names);
    }
  }
  const auto plans = s.store.list_jobs(filter, *before, static_cast<int>(*limit));
  api::json items = api::json::array();
  for (const StoredJob& p : plans) {
    // A plan running here has newer progress than its stored record.
    const auto text = s.jobs.live_text(p.id);
    api::json item = api::json::parse(text ? *text : p.resource);
    item.erase("result");
    // A port search's candidates may run to 10,000 points: a list names their count.
    if (k.kind == api::JobKind::port_search) {
      api::json& candidates = item["request"]["candidates"];
      candidates = {{"count", candidates["points"].size()}};
    }
    items.push_back(std::move(item));
  }
  const bool more = static_cast<long>(plans.size()) == *limit;
  send_json(res, 200,
            api::json{{"items", items},
                      {"next_page_token",
                       more ? api::json(std::to_string(plans.back().seq)) : api::json(nullptr)}});
}

void get_job(const JobRoutes& k, Services& s, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto text = s.jobs.resource_text(id);
  if (!text) return job_not_found(k, res, id);
  send_json(res, 200, *text);
}

void delete_job(const JobRoutes& k, Services& s, const httplib::Request& req,
                httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto outcome = s.jobs.cancel(id);
  switch (outcome.kind) {
    case JobService::Cancelled::not_found:
      return job_not_found(k, res, id);
    case JobService::Cancelled::cancelling:
      return send_json(res, 202, outcome.resource);
    case JobService::Cancelled::finished:
      if (!s.store.delete_finished_job(id)) return job_not_found(k, res, id);  // another DELETE won
      res.status = 204;
      return;
  }
}

std::string sse_event(const std::string& name, const api::json& data) {
  return "event: " + name + "\ndata: " + data.dump() + "\n\n";
}

std::string final_event(const std::string& id, api::PlanState status) {
  return sse_event("end", {{"id", id}, {"status", api::plan_state_name(status)}});
}

// The `end` event of a job that has ended; nothing while it has not.
std::optional<std::string> end_event(const std::string& id, const api::json& job) {
  const auto status = api::parse_plan_state(job.at("status").get<std::string>());
  if (!status || !api::is_final(*status)) return std::nullopt;
  return final_event(id, *status);
}

// One job's event stream: progress at most every 100 ms while something
// changes, then one `end` event. It reads the job as GET does (this replica's
// live record, or the store's, which the replica running it updates every
// heartbeat), and sleeps on the job's change feed in between; writes happen
// outside any lock, so a slow client never holds up a worker.
class EventStream {
 public:
  EventStream(std::string id, std::shared_ptr<LongRequestSlot> slot, JobService& jobs, Store& store)
      : id_(std::move(id)),
        slot_(std::move(slot)),
        watch_(jobs.watch(id_)),
        jobs_(jobs),
        store_(store) {}

  // httplib's content provider: false ends the stream.
  bool next(httplib::DataSink& sink) {
    if (started_) wait_for_change();
    started_ = true;
    bool end = false;
    std::optional<std::string> text = read_event(&end);
    if (!text) return false;
    if (text->empty())
      *text = jobs_.accepting() ? ": keep-alive\n\n" : ": the server is stopping\n\n";
    if (!sink.write(text->data(), text->size())) return false;
    current_request().streamed_bytes += text->size();
    last_sent_ = std::chrono::steady_clock::now();
    if (end) sink.done();
    return true;
  }

 private:
  // Throttle, then wait (in short slices, so shutdown is not held up) for a change.
  void wait_for_change() {
    using clock = std::chrono::steady_clock;
    std::this_thread::sleep_until(last_sent_ + std::chrono::milliseconds(100));
    watch_->wait(clock::now() +
                 std::min<clock::duration>(std::chrono::seconds(1), jobs_.poll_interval()));
  }

  // The next event's text ("" for none yet; nullopt: the stream ends with no
  // more to say), with *end set when it is the last.
  std::optional<std::string> read_event(bool* end) {
    std::optional<std::string> current;
    try {
      current = jobs_.resource_text(id_);
      if (!current) {
        // Deleted, so it had ended, since this stream's last read: its
        // tombstone says how.
        const auto status = store_.deleted_job_status(id_);
        if (!status) return std::nullopt;  // deleted longer ago than a stream can wait
        *end = true;
        return final_event(id_, *status);
      }
    } catch (const StoreUnavailable&) {
      return std::string();  // the database is away: keep the stream; the job goes on
    }
    const api::json job = api::json::parse(*current);
    if (auto e = end_event(id_, job)) {
      *end = true;
      return e;
    }
    api::json data = job.at("progress");
    data["status"] = job.at("status");
    std::string progress = data.dump();
    if (progress == last_progress_) return std::string();
    last_progress_ = std::move(progress);
    return sse_event("progress", data);
  }

  const std::string id_;
  const std::shared_ptr<LongRequestSlot> slot_;  // released with the stream
  const std::unique_ptr<ChangeFeed::Watch> watch_;
  JobService& jobs_;
  Store& store_;
  std::string last_progress_;
  bool started_ = false;
  std::chrono::steady_clock::time_point last_sent_;
};

void job_events(const JobRoutes& k, Services& s, const httplib::Request& req,
                httplib::Response& res) {
  const std::string id = req.matches[1];
  const auto first = s.jobs.resource_text(id);
  if (!first) return job_not_found(k, res, id);
  if (const auto end = end_event(id, api::json::parse(*first))) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(*end, "text/event-stream");
    return;
  }
  auto slot = std::make_shared<LongRequestSlot>();
  if (!slot->held()) {
    res.set_header("Retry-After", "5");
    return send_problem(res, 503, "busy", "Too many open streams",
                        "the server holds " + std::to_string(kMaxLongRequests) +
                            " waiting requests and streams; retry later");
  }
  res.set_header("Cache-Control", "no-store");
  auto stream = std::make_shared<EventStream>(id, std::move(slot), s.jobs, s.store);
  res.set_chunked_content_provider(
      "text/event-stream",
      [stream](std::size_t, httplib::DataSink& sink) { return stream->next(sink); });
}

std::vector<Route> job_routes(const JobRoutes& k, Services& s) {
  using R = const httplib::Request&;
  using W = httplib::Response&;
  const std::string one = std::string(k.collection) + "/(" + k.id_prefix + "[0-9a-f]{32})";
  const std::string shown = std::string(k.collection) + "/{id}";
  return {
      {k.collection,
       k.collection,
       {{"POST", [&k, &s](R req, W res) { create_job(k, s, req, res); }},
        {"GET", [&k, &s](R req, W res) { list_jobs(k, s, req, res); }}}},
      {one,
       shown,
       {{"GET", [&k, &s](R req, W res) { get_job(k, s, req, res); }},
        {"DELETE", [&k, &s](R req, W res) { delete_job(k, s, req, res); }}}},
      {one + "/events",
       shown + "/events",
       {{"GET", [&k, &s](R req, W res) { job_events(k, s, req, res); }}}},
  };
}

}  // namespace

std::vector<Route> plan_routes(Services& s) {
  std::vector<Route> routes = job_routes(kPlans, s);
  for (Route& r : job_routes(kPortSearches, s)) routes.push_back(std::move(r));
  return routes;
}

}  // namespace mirsplan::server

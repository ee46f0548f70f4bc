// The store in PostgreSQL, shared by every replica: scenes, plans and the
// queue (store.h). Claims take a row with FOR UPDATE SKIP LOCKED, so two
// replicas never claim one plan; lease times are the database's clock, so
// the replicas' clocks do not matter. Writes NOTIFY channel `mirsplan` with
// "q <id>" (work queued) or "p <id>" (a plan changed); a listener connection
// hands them to the service as wake-ups; it polls as well, so a lost
// notification (or a listener that is reconnecting) costs latency only.
#include <atomic>
#include <chrono>
#include <iterator>
#include <thread>

#include <poll.h>

#include "server/store/pg_connection.h"
#include "server/store/store.h"
#include "server/store/stored_names.h"

namespace mirsplan::server {
namespace {

constexpr int kPoolSize = 16;                       // connections per replica, the listener's aside
constexpr long long kMigrationLock = 0x6d69727370;  // pg_advisory_xact_lock key ("mirsp")
constexpr const char* kPlanColumns =
    "id, seq, scene_id, status, resource, attempt, cancel_requested, kind";

// Versioned schema: each runs once, in order, recorded in mirsplan_schema.
constexpr const char* kMigrations[] = {
    "CREATE TABLE scenes (seq BIGSERIAL PRIMARY KEY, id TEXT UNIQUE NOT NULL,"
    " summary TEXT NOT NULL, document TEXT NOT NULL);"
    "CREATE TABLE plans (seq BIGSERIAL PRIMARY KEY, id TEXT UNIQUE NOT NULL,"
    " scene_id TEXT NOT NULL, status TEXT NOT NULL, resource TEXT NOT NULL,"
    " attempt INTEGER NOT NULL DEFAULT 0, lease_owner TEXT, lease_until TIMESTAMPTZ,"
    " cancel_requested BOOLEAN NOT NULL DEFAULT FALSE);"
    "CREATE INDEX plans_by_scene ON plans (scene_id, seq);"
    "CREATE INDEX plans_by_status ON plans (status, seq);"
    // The claim's scan: only unfinished plans, oldest first.
    "CREATE INDEX plans_claimable ON plans (seq) WHERE status IN ('queued', 'running');",
    // 2: who submitted a plan, for --max-plans-per-token.
    "ALTER TABLE plans ADD COLUMN token_id TEXT;"
    "CREATE INDEX plans_by_token ON plans (token_id) WHERE status IN ('queued', 'running');",
    // 3: the final status of deleted plans, for a while (store.h).
    "CREATE TABLE plan_tombstones (id TEXT PRIMARY KEY, status TEXT NOT NULL,"
    " deleted_at TIMESTAMPTZ NOT NULL DEFAULT now());"
    "CREATE INDEX plan_tombstones_by_age ON plan_tombstones (deleted_at);",
    // 4: port searches share the queue (store.h JobFilter).
    "ALTER TABLE plans ADD COLUMN kind TEXT NOT NULL DEFAULT 'plan';"
    "CREATE INDEX plans_by_kind ON plans (kind, seq);",
    // 5: an imported scene's source surfaces (StoredScene::sources); NULL for
    // none. IF NOT EXISTS: a column added by hand before this step is kept.
    "ALTER TABLE scenes ADD COLUMN IF NOT EXISTS sources TEXT;",
};

StoredJob plan_row(const PgResult& r, int row) {
  return {r.text(row, 0),
          r.integer(row, 1),
          r.text(row, 2),
          stored_state(r.text(row, 3), "postgresql"),
          r.text(row, 4),
          static_cast<int>(r.integer(row, 5)),
          r.boolean(row, 6),
          {},  // token_id: only counted, never read back
          stored_kind(r.text(row, 7))};
}

std::string seconds_text(double seconds) { return std::to_string(seconds); }

class PostgresStore final : public Store {
 public:
  explicit PostgresStore(const std::string& url) : url_(url), pool_(url, kPoolSize) {
    migrate();
    listener_ = std::thread([this] { listen_loop(); });
  }
  ~PostgresStore() override {
    stop_ = true;
    if (listener_.joinable()) listener_.join();
  }

  void put_scene(StoredScene& s) override {
    const PgResult r = exec("put_scene",
                            "INSERT INTO scenes (id, summary, document, sources)"
                            " VALUES ($1, $2, $3, NULLIF($4, '')) RETURNING seq",
                            {s.id, s.summary, s.document, s.sources});
    s.seq = r.integer(0, 0);
  }

  std::optional<StoredScene> get_scene(const std::string& id) override {
    const PgResult r =
        exec("get_scene", "SELECT id, seq, summary, document FROM scenes WHERE id = $1", {id});
    if (r.rows() == 0) return std::nullopt;
    return StoredScene{r.text(0, 0), r.integer(0, 1), r.text(0, 2), r.text(0, 3)};
  }

  std::optional<std::string> get_scene_sources(const std::string& id) override {
    const PgResult r = exec("get_scene_sources", "SELECT sources FROM scenes WHERE id = $1", {id});
    if (r.rows() == 0) return std::nullopt;
    return r.text(0, 0);  // NULL reads as ""
  }

  bool scene_exists(const std::string& id) override {
    return exec("scene_exists", "SELECT 1 FROM scenes WHERE id = $1", {id}).rows() > 0;
  }

  std::vector<StoredScene> list_scenes(std::int64_t before, int limit) override {
    const PgResult r = exec("list_scenes",
                            "SELECT id, seq, summary FROM scenes WHERE ($1::bigint = 0 OR seq < $1)"
                            " ORDER BY seq DESC LIMIT $2",
                            {std::to_string(before), std::to_string(limit)});
    std::vector<StoredScene> out;
    for (int i = 0; i < r.rows(); ++i)
      out.push_back({r.text(i, 0), r.integer(i, 1), r.text(i, 2), {}});
    return out;
  }

  bool delete_scene(const std::string& id) override {
    return exec("delete_scene", "DELETE FROM scenes WHERE id = $1 RETURNING id", {id}).rows() > 0;
  }

  bool insert_job(StoredJob& p) override {
    const PgResult r =
        exec("insert_job",
             "WITH i AS (INSERT INTO plans (id, scene_id, status, resource, token_id, kind)"
             " SELECT $1, $2, $3, $4, NULLIF($5, ''), $6 WHERE EXISTS (SELECT 1 FROM scenes"
             " WHERE id = $2) RETURNING seq, id) SELECT seq, pg_notify('mirsplan', 'q ' || id)"
             " FROM i",
             {p.id, p.scene_id, api::plan_state_name(p.status), p.resource, p.token_id,
              api::job_kind_name(p.kind)});
    if (r.rows() == 0) return false;
    p.seq = r.integer(0, 0);
    return true;
  }

  std::optional<StoredJob> get_job(const std::string& id) override {
    const PgResult r =
        exec("get_job", std::string("SELECT ") + kPlanColumns + " FROM plans WHERE id = $1", {id});
    if (r.rows() == 0) return std::nullopt;
    return plan_row(r, 0);
  }

  std::vector<StoredJob> list_jobs(const JobFilter& f, std::int64_t before, int limit) override {
    const PgResult r =
        exec("list_jobs",
             std::string("SELECT ") + kPlanColumns +
                 " FROM plans WHERE ($1::bigint = 0 OR seq < $1) AND ($2::text IS NULL OR"
                 " scene_id = $2) AND ($3::text IS NULL OR status = $3) AND ($5::text IS NULL OR"
                 " kind = $5) ORDER BY seq DESC LIMIT $4",
             {std::to_string(before), f.scene_id,
              f.status ? PgParam(api::plan_state_name(*f.status)) : std::nullopt,
              std::to_string(limit), f.kind ? PgParam(api::job_kind_name(*f.kind)) : std::nullopt});
    return rows(r);
  }

  bool delete_finished_job(const std::string& id) override {
    // One statement: the row goes, its tombstone comes, old tombstones go
    // (the parts see one snapshot, so the pruning never meets the new one).
    return exec("delete_job",
                "WITH gone AS (DELETE FROM plans WHERE id = $1 AND status IN ('succeeded',"
                " 'failed', 'cancelled') RETURNING id, status),"
                " kept AS (INSERT INTO plan_tombstones (id, status) SELECT id, status FROM gone"
                " ON CONFLICT (id) DO UPDATE SET status = EXCLUDED.status, deleted_at = now()"
                " RETURNING id),"
                " pruned AS (DELETE FROM plan_tombstones WHERE deleted_at < now() - $2::float8 * "
                "interval"
                " '1 second') SELECT id FROM kept",
                {id, std::to_string(kTombstoneSeconds)})
               .rows() > 0;
  }

  std::optional<api::PlanState> deleted_job_status(const std::string& id) override {
    const PgResult r = exec("deleted_job_status",
                            "SELECT status FROM plan_tombstones WHERE id = $1 AND deleted_at >="
                            " now() - $2::float8 * interval '1 second'",
                            {id, std::to_string(kTombstoneSeconds)});
    if (r.rows() == 0) return std::nullopt;
    return stored_state(r.text(0, 0), "postgresql");
  }

  std::vector<StoredJob> unfinished_jobs() override {
    return rows(exec("unfinished_jobs", std::string("SELECT ") + kPlanColumns +
                                            " FROM plans WHERE status IN ('queued', 'running')"
                                            " ORDER BY seq"));
  }

  JobCounts job_counts() override {
    const PgResult r =
        exec("job_counts", "SELECT kind, status, COUNT(*) FROM plans GROUP BY kind, status");
    JobCounts out;
    for (int i = 0; i < r.rows(); ++i)
      out[{stored_kind(r.text(i, 0)), stored_state(r.text(i, 1), "postgresql")}] =
          static_cast<long>(r.integer(i, 2));
    return out;
  }

  long queued_count() override {
    return static_cast<long>(
        exec("queued_count", "SELECT COUNT(*) FROM plans WHERE status = 'queued'").integer(0, 0));
  }

  long unfinished_count(const std::string& token_id) override {
    return static_cast<long>(exec("unfinished_count",
                                  "SELECT COUNT(*) FROM plans WHERE token_id = $1 AND status IN"
                                  " ('queued', 'running')",
                                  {token_id})
                                 .integer(0, 0));
  }

  std::optional<StoredJob> claim(const std::string& owner, double lease_seconds,
                                 const ClaimEdit& edit) override {
    LatencyTimer timer(latency_, "claim");
    auto conn = pool_.borrow();
    try {
      conn.exec("BEGIN");
      // SKIP LOCKED: a row another replica is claiming right now is passed over.
      const PgResult r = conn.exec(std::string("SELECT ") + kPlanColumns +
                                   " FROM plans WHERE status = 'queued' OR (status = 'running'"
                                   " AND lease_until < now()) ORDER BY seq LIMIT 1"
                                   " FOR UPDATE SKIP LOCKED");
      if (r.rows() == 0) {
        conn.exec("COMMIT");
        return std::nullopt;
      }
      StoredJob plan = plan_row(r, 0);
      edit(plan);
      const bool running = plan.status == api::PlanState::running;
      conn.exec(
          "WITH u AS (UPDATE plans SET status = $1, resource = $2, attempt = $3,"
          " lease_owner = $4, lease_until = now() + $5::float8 * interval '1 second',"
          " cancel_requested = FALSE WHERE id = $6 RETURNING id)"
          " SELECT pg_notify('mirsplan', 'p ' || id) FROM u",
          {api::plan_state_name(plan.status), plan.resource, std::to_string(plan.attempt),
           running ? PgParam(owner) : std::nullopt,
           running ? PgParam(seconds_text(lease_seconds)) : std::nullopt, plan.id});
      conn.exec("COMMIT");
      plan.cancel_requested = false;
      return plan;
    } catch (...) {
      // A transaction left open would go back to the pool with its row locks.
      if (conn->healthy()) PQclear(PQexec(conn->raw(), "ROLLBACK"));
      throw;
    }
  }

  std::optional<bool> update_job(const StoredJob& p, api::PlanState expected,
                                 double lease_seconds) override {
    const bool running = p.status == api::PlanState::running;
    const PgResult r =
        exec("update_job",
             "WITH u AS (UPDATE plans SET status = $1, resource = $2,"
             " lease_until = now() + $3::float8 * interval '1 second',"
             " lease_owner = CASE WHEN $3::float8 IS NULL THEN NULL ELSE lease_owner END"
             " WHERE id = $4 AND status = $5 AND attempt = $6 RETURNING id, cancel_requested)"
             " SELECT cancel_requested, pg_notify('mirsplan', 'p ' || id) FROM u",
             {api::plan_state_name(p.status), p.resource,
              running ? PgParam(seconds_text(lease_seconds)) : std::nullopt, p.id,
              api::plan_state_name(expected), std::to_string(p.attempt)});
    if (r.rows() == 0) return std::nullopt;
    return r.boolean(0, 0);
  }

  bool request_cancel(const std::string& id) override {
    return exec("request_cancel",
                "UPDATE plans SET cancel_requested = TRUE WHERE id = $1 AND status = 'running'"
                " RETURNING id",
                {id})
               .rows() > 0;
  }

  void release_all_leases() override {}  // other replicas may hold them: they lapse by time

  void set_change_listener(ChangeListener listener) override {
    std::lock_guard lock(listener_mutex_);
    on_change_ = std::move(listener);
  }
  bool changes_are_pushed() const override { return listening_; }
  const char* backend() const override { return "postgresql"; }

 private:
  // One statement on a pooled connection, timed under `operation`.
  PgResult exec(const char* operation, const std::string& sql,
                const std::vector<PgParam>& params = {}) {
    LatencyTimer timer(latency_, operation);
    return pool_.borrow().exec(sql, params);
  }

  static std::vector<StoredJob> rows(const PgResult& r) {
    std::vector<StoredJob> out;
    for (int i = 0; i < r.rows(); ++i) out.push_back(plan_row(r, i));
    return out;
  }

  // Under an advisory lock, so replicas starting together migrate once.
  void migrate() {
    auto conn = pool_.borrow();
    conn.exec("BEGIN");
    conn.exec("SELECT pg_advisory_xact_lock($1::bigint)", {std::to_string(kMigrationLock)});
    conn.exec(
        "CREATE TABLE IF NOT EXISTS mirsplan_schema (version INTEGER PRIMARY KEY,"
        " applied_at TIMESTAMPTZ NOT NULL DEFAULT now())");
    const long long version =
        conn.exec("SELECT COALESCE(MAX(version), 0) FROM mirsplan_schema").integer(0, 0);
    for (std::size_t v = static_cast<std::size_t>(version); v < std::size(kMigrations); ++v) {
      conn.exec(kMigrations[v]);
      conn.exec("INSERT INTO mirsplan_schema (version) VALUES ($1)", {std::to_string(v + 1)});
    }
    conn.exec("COMMIT");
  }

  void listen_loop() {
    while (!stop_) {
      try {
        PgConnection conn(url_);
        conn.exec("LISTEN mirsplan");
        listening_ = true;
        notify("", true);  // what was queued while the listener was away
        while (!stop_) {
          pollfd fd{PQsocket(conn.raw()), POLLIN, 0};
          if (::poll(&fd, 1, 200) < 0) break;
          if (!PQconsumeInput(conn.raw())) break;
          while (PGnotify* n = PQnotifies(conn.raw())) {
            const std::string payload = n->extra;
            PQfreemem(n);
            if (payload.size() > 2) notify(payload.substr(2), payload[0] == 'q');
          }
        }
      } catch (const std::exception&) {
        // Unreachable: the service polls meanwhile; try again shortly.
      }
      listening_ = false;
      for (int i = 0; i < 5 && !stop_; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }

  void notify(const std::string& id, bool queued) {
    std::lock_guard lock(listener_mutex_);
    if (on_change_) on_change_(id, queued);
  }

  const std::string url_;
  PgPool pool_;
  std::thread listener_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> listening_{false};
  std::mutex listener_mutex_;
  ChangeListener on_change_;
};

}  // namespace

std::unique_ptr<Store> open_postgres_store(const std::string& url) {
  try {
    return std::make_unique<PostgresStore>(url);
  } catch (const StoreUnavailable& e) {
    throw std::runtime_error(std::string("--database: ") + e.what());
  }
}

}  // namespace mirsplan::server

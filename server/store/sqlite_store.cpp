#include <chrono>
#include <filesystem>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include <sqlite3.h>

#include "server/store/store.h"
#include "server/store/stored_names.h"

namespace mirsplan::server {
namespace {

class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    return p ? std::string(p, sqlite3_column_bytes(stmt_, column)) : std::string();
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// The status column holds plan_state_name(); anything else is a corrupt row.
constexpr const char* kPlanColumns =
    "id, seq, scene_id, status, resource, attempt, cancel_requested, kind";

StoredJob plan_row(const Statement& q) {
  return {q.text(0),
          q.integer(1),
          q.text(2),
          stored_state(q.text(3), "sqlite"),
          q.text(4),
          static_cast<int>(q.integer(5)),
          q.integer(6) != 0,
          {},  // token_id: only counted, never read back
          stored_kind(q.text(7))};
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Versioned schema, in PRAGMA user_version: each step runs once, in order.
// Version 1 is the schema before leases (its CREATEs are idempotent, so a
// file made before versioning, at user_version 0, passes through it).
constexpr const char* kMigrations[] = {
    "CREATE TABLE IF NOT EXISTS scenes (seq INTEGER PRIMARY KEY AUTOINCREMENT,"
    " id TEXT UNIQUE NOT NULL, summary TEXT NOT NULL, document TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS plans (seq INTEGER PRIMARY KEY AUTOINCREMENT,"
    " id TEXT UNIQUE NOT NULL, scene_id TEXT NOT NULL, status TEXT NOT NULL,"
    " resource TEXT NOT NULL);"
    "CREATE INDEX IF NOT EXISTS plans_by_scene ON plans (scene_id, seq);"
    "CREATE INDEX IF NOT EXISTS plans_by_status ON plans (status, seq);",
    // 2: the queue's lease and fence (see store.h).
    "ALTER TABLE plans ADD COLUMN attempt INTEGER NOT NULL DEFAULT 0;"
    "ALTER TABLE plans ADD COLUMN lease_owner TEXT;"
    "ALTER TABLE plans ADD COLUMN lease_until REAL;"
    "ALTER TABLE plans ADD COLUMN cancel_requested INTEGER NOT NULL DEFAULT 0;",
    // 3: who submitted a plan, for --max-plans-per-token.
    // (In parentheses: clang takes two literals joined in an array for a
    // missing comma.)
    ("ALTER TABLE plans ADD COLUMN token_id TEXT;"
     "CREATE INDEX plans_by_token ON plans (token_id, status);"),
    // 4: the final status of deleted plans, for a while (store.h).
    ("CREATE TABLE plan_tombstones (id TEXT PRIMARY KEY, status TEXT NOT NULL,"
     " deleted_at REAL NOT NULL);"
     "CREATE INDEX plan_tombstones_by_age ON plan_tombstones (deleted_at);"),
    // 5: port searches share the queue (store.h JobFilter).
    ("ALTER TABLE plans ADD COLUMN kind TEXT NOT NULL DEFAULT 'plan';"
     "CREATE INDEX plans_by_kind ON plans (kind, seq);"),
    // 6: an imported scene's source surfaces (StoredScene::sources); NULL for none.
    "ALTER TABLE scenes ADD COLUMN sources TEXT;",
};

class SqliteStore final : public Store {
 public:
  explicit SqliteStore(const std::string& data_dir) {
    std::string path = ":memory:";
    if (data_dir != ":memory:") {
      std::filesystem::create_directories(data_dir);
      path = (std::filesystem::path(data_dir) / "mirsplan.db").string();
    }
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
      const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw std::runtime_error("cannot open " + path + ": " + message);
    }
    sqlite3_busy_timeout(db_, 5000);
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");  // with WAL: durable across a crash of the process
    migrate();
  }
  ~SqliteStore() override { sqlite3_close(db_); }

  void put_scene(StoredScene& s) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "put_scene");
    Statement(db_,
              "INSERT INTO scenes (id, summary, document, sources) VALUES (?, ?, ?, NULLIF(?, ''))")
        .bind(1, s.id)
        .bind(2, s.summary)
        .bind(3, s.document)
        .bind(4, s.sources)
        .step();
    s.seq = sqlite3_last_insert_rowid(db_);
  }

  std::optional<StoredScene> get_scene(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "get_scene");
    Statement q(db_, "SELECT id, seq, summary, document FROM scenes WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return StoredScene{q.text(0), q.integer(1), q.text(2), q.text(3)};
  }

  std::optional<std::string> get_scene_sources(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "get_scene_sources");
    Statement q(db_, "SELECT sources FROM scenes WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return q.text(0);  // NULL reads as ""
  }

  bool scene_exists(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "scene_exists");
    Statement q(db_, "SELECT 1 FROM scenes WHERE id = ?");
    q.bind(1, id);
    return q.step();
  }

  std::vector<StoredScene> list_scenes(std::int64_t before, int limit) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "list_scenes");
    Statement q(
        db_,
        "SELECT id, seq, summary FROM scenes WHERE (? = 0 OR seq < ?) ORDER BY seq DESC LIMIT ?");
    q.bind(1, before).bind(2, before).bind(3, static_cast<std::int64_t>(limit));
    std::vector<StoredScene> out;
    while (q.step()) out.push_back({q.text(0), q.integer(1), q.text(2), {}});
    return out;
  }

  bool delete_scene(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "delete_scene");
    Statement(db_, "DELETE FROM scenes WHERE id = ?").bind(1, id).step();
    return sqlite3_changes(db_) > 0;
  }

  bool insert_job(StoredJob& p) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "insert_job");
    Statement(
        db_,
        "INSERT INTO plans (id, scene_id, status, resource, token_id, kind)"
        " SELECT ?, ?, ?, ?, NULLIF(?, ''), ? WHERE EXISTS (SELECT 1 FROM scenes WHERE id = ?)")
        .bind(1, p.id)
        .bind(2, p.scene_id)
        .bind(3, api::plan_state_name(p.status))
        .bind(4, p.resource)
        .bind(5, p.token_id)
        .bind(6, api::job_kind_name(p.kind))
        .bind(7, p.scene_id)
        .step();
    if (sqlite3_changes(db_) == 0) return false;
    p.seq = sqlite3_last_insert_rowid(db_);
    return true;
  }

  std::optional<StoredJob> get_job(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "get_job");
    Statement q(db_, (std::string("SELECT ") + kPlanColumns + " FROM plans WHERE id = ?").c_str());
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return plan_row(q);
  }

  std::vector<StoredJob> list_jobs(const JobFilter& f, std::int64_t before, int limit) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "list_jobs");
    Statement q(db_, (std::string("SELECT ") + kPlanColumns +
                      " FROM plans WHERE (? = 0 OR seq < ?) AND (? = '' OR scene_id = ?)"
                      " AND (? = '' OR status = ?) AND (? = '' OR kind = ?)"
                      " ORDER BY seq DESC LIMIT ?")
                         .c_str());
    const std::string scene = f.scene_id.value_or("");
    const std::string status = f.status ? api::plan_state_name(*f.status) : "";
    const std::string kind = f.kind ? api::job_kind_name(*f.kind) : "";
    q.bind(1, before).bind(2, before).bind(3, scene).bind(4, scene).bind(5, status).bind(6, status);
    q.bind(7, kind).bind(8, kind).bind(9, static_cast<std::int64_t>(limit));
    std::vector<StoredJob> out;
    while (q.step()) out.push_back(plan_row(q));
    return out;
  }

  bool delete_finished_job(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "delete_job");
    const double now = unix_seconds();
    Transaction tx(*this);
    Statement(db_, "DELETE FROM plan_tombstones WHERE deleted_at < ?")
        .bind(1, now - kTombstoneSeconds)
        .step();
    Statement(db_,
              "INSERT OR REPLACE INTO plan_tombstones (id, status, deleted_at) SELECT id, status, ?"
              " FROM plans WHERE id = ? AND status IN ('succeeded', 'failed', 'cancelled')")
        .bind(1, now)
        .bind(2, id)
        .step();
    if (sqlite3_changes(db_) == 0) return false;
    Statement(db_, "DELETE FROM plans WHERE id = ?").bind(1, id).step();
    tx.commit();
    return true;
  }

  std::optional<api::PlanState> deleted_job_status(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "deleted_job_status");
    Statement q(db_, "SELECT status FROM plan_tombstones WHERE id = ? AND deleted_at >= ?");
    q.bind(1, id).bind(2, unix_seconds() - kTombstoneSeconds);
    if (!q.step()) return std::nullopt;
    return stored_state(q.text(0), "sqlite");
  }

  std::vector<StoredJob> unfinished_jobs() override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "unfinished_jobs");
    Statement q(db_, (std::string("SELECT ") + kPlanColumns +
                      " FROM plans WHERE status IN ('queued', 'running') ORDER BY seq")
                         .c_str());
    std::vector<StoredJob> out;
    while (q.step()) out.push_back(plan_row(q));
    return out;
  }

  JobCounts job_counts() override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "job_counts");
    Statement q(db_, "SELECT kind, status, COUNT(*) FROM plans GROUP BY kind, status");
    JobCounts out;
    while (q.step())
      out[{stored_kind(q.text(0)), stored_state(q.text(1), "sqlite")}] =
          static_cast<long>(q.integer(2));
    return out;
  }

  long queued_count() override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "queued_count");
    Statement q(db_, "SELECT COUNT(*) FROM plans WHERE status = 'queued'");
    q.step();
    return static_cast<long>(q.integer(0));
  }

  long unfinished_count(const std::string& token_id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "unfinished_count");
    Statement q(
        db_, "SELECT COUNT(*) FROM plans WHERE token_id = ? AND status IN ('queued', 'running')");
    q.bind(1, token_id);
    q.step();
    return static_cast<long>(q.integer(0));
  }

  std::optional<StoredJob> claim(const std::string& owner, double lease_seconds,
                                 const ClaimEdit& edit) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "claim");
    const double now = unix_seconds();
    Transaction tx(*this);
    Statement q(db_, (std::string("SELECT ") + kPlanColumns +
                      " FROM plans WHERE status = 'queued' OR (status = 'running' AND"
                      " lease_until < ?) ORDER BY seq LIMIT 1")
                         .c_str());
    q.bind(1, now);
    if (!q.step()) return std::nullopt;
    StoredJob plan = plan_row(q);
    edit(plan);
    const bool running = plan.status == api::PlanState::running;
    Statement u(db_,
                "UPDATE plans SET status = ?, resource = ?, attempt = ?, lease_owner = ?,"
                " lease_until = ?, cancel_requested = 0 WHERE id = ?");
    u.bind(1, api::plan_state_name(plan.status)).bind(2, plan.resource);
    u.bind(3, static_cast<std::int64_t>(plan.attempt));
    if (running) u.bind(4, owner).bind(5, now + lease_seconds);
    u.bind(6, plan.id).step();
    tx.commit();
    plan.cancel_requested = false;
    return plan;
  }

  std::optional<bool> update_job(const StoredJob& p, api::PlanState expected,
                                 double lease_seconds) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "update_job");
    const bool running = p.status == api::PlanState::running;
    Statement u(db_,
                "UPDATE plans SET status = ?, resource = ?, lease_until = ?,"
                " lease_owner = CASE WHEN ? THEN lease_owner END"
                " WHERE id = ? AND status = ? AND attempt = ? RETURNING cancel_requested");
    u.bind(1, api::plan_state_name(p.status)).bind(2, p.resource);
    if (running) u.bind(3, unix_seconds() + lease_seconds);
    u.bind(4, static_cast<std::int64_t>(running)).bind(5, p.id);
    u.bind(6, api::plan_state_name(expected)).bind(7, static_cast<std::int64_t>(p.attempt));
    if (!u.step()) return std::nullopt;
    return u.integer(0) != 0;
  }

  bool request_cancel(const std::string& id) override {
    std::lock_guard lock(mutex_);
    LatencyTimer timer(latency_, "request_cancel");
    Statement(db_, "UPDATE plans SET cancel_requested = 1 WHERE id = ? AND status = 'running'")
        .bind(1, id)
        .step();
    return sqlite3_changes(db_) > 0;
  }

  void release_all_leases() override {
    std::lock_guard lock(mutex_);
    exec("UPDATE plans SET lease_until = 0 WHERE status = 'running'");
  }

  void set_change_listener(ChangeListener) override {}       // no other writer
  bool changes_are_pushed() const override { return true; }  // every change is this process's
  const char* backend() const override { return "sqlite"; }

 private:
  // BEGIN IMMEDIATE … COMMIT, rolled back if the scope ends first.
  class Transaction {
   public:
    explicit Transaction(SqliteStore& store) : store_(store) { store_.exec("BEGIN IMMEDIATE"); }
    ~Transaction() {
      if (!done_) sqlite3_exec(store_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
    void commit() {
      store_.exec("COMMIT");
      done_ = true;
    }

   private:
    SqliteStore& store_;
    bool done_ = false;
  };

  void migrate() {
    Statement q(db_, "PRAGMA user_version");
    q.step();
    const auto version = static_cast<std::size_t>(q.integer(0));
    for (std::size_t v = version; v < std::size(kMigrations); ++v) {
      Transaction tx(*this);
      exec(kMigrations[v]);
      exec(("PRAGMA user_version = " + std::to_string(v + 1)).c_str());
      tx.commit();
    }
  }

  void exec(const char* sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error ? error : "unknown error";
      sqlite3_free(error);
      throw std::runtime_error(std::string("sqlite: ") + message);
    }
  }

  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace

std::unique_ptr<Store> open_sqlite_store(const std::string& data_dir) {
  return std::make_unique<SqliteStore>(data_dir);
}

}  // namespace mirsplan::server

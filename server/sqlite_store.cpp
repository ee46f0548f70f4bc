#include <filesystem>
#include <mutex>
#include <stdexcept>

#include <sqlite3.h>

#include "server/store.h"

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
api::PlanState stored_state(const std::string& name) {
  if (const auto state = api::parse_plan_state(name)) return *state;
  throw std::runtime_error("sqlite: a plan row has an unknown status '" + name + "'");
}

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
    exec(
        "CREATE TABLE IF NOT EXISTS scenes (seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT UNIQUE "
        "NOT NULL,"
        " summary TEXT NOT NULL, document TEXT NOT NULL)");
    exec(
        "CREATE TABLE IF NOT EXISTS plans (seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT UNIQUE "
        "NOT NULL,"
        " scene_id TEXT NOT NULL, status TEXT NOT NULL, resource TEXT NOT NULL)");
    exec("CREATE INDEX IF NOT EXISTS plans_by_scene ON plans (scene_id, seq)");
    exec("CREATE INDEX IF NOT EXISTS plans_by_status ON plans (status, seq)");
  }
  ~SqliteStore() override { sqlite3_close(db_); }

  void put_scene(StoredScene& s) override {
    std::lock_guard lock(mutex_);
    Statement(db_, "INSERT INTO scenes (id, summary, document) VALUES (?, ?, ?)")
        .bind(1, s.id)
        .bind(2, s.summary)
        .bind(3, s.document)
        .step();
    s.seq = sqlite3_last_insert_rowid(db_);
  }

  std::optional<StoredScene> get_scene(const std::string& id) override {
    std::lock_guard lock(mutex_);
    Statement q(db_, "SELECT id, seq, summary, document FROM scenes WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return StoredScene{q.text(0), q.integer(1), q.text(2), q.text(3)};
  }

  std::vector<StoredScene> list_scenes(std::int64_t before, int limit) override {
    std::lock_guard lock(mutex_);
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
    Statement(db_, "DELETE FROM scenes WHERE id = ?").bind(1, id).step();
    return sqlite3_changes(db_) > 0;
  }

  void put_plan(StoredPlan& p) override {
    std::lock_guard lock(mutex_);
    Statement(
        db_,
        "INSERT INTO plans (id, scene_id, status, resource) VALUES (?, ?, ?, ?) "
        "ON CONFLICT(id) DO UPDATE SET status = excluded.status, resource = excluded.resource")
        .bind(1, p.id)
        .bind(2, p.scene_id)
        .bind(3, api::plan_state_name(p.status))
        .bind(4, p.resource)
        .step();
    Statement q(db_, "SELECT seq FROM plans WHERE id = ?");
    q.bind(1, p.id);
    if (q.step()) p.seq = q.integer(0);
  }

  std::optional<StoredPlan> get_plan(const std::string& id) override {
    std::lock_guard lock(mutex_);
    Statement q(db_, "SELECT id, seq, scene_id, status, resource FROM plans WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return StoredPlan{q.text(0), q.integer(1), q.text(2), stored_state(q.text(3)), q.text(4)};
  }

  std::vector<StoredPlan> list_plans(const PlanFilter& f, std::int64_t before, int limit) override {
    std::lock_guard lock(mutex_);
    Statement q(
        db_,
        "SELECT id, seq, scene_id, status, resource FROM plans WHERE (? = 0 OR seq < ?)"
        " AND (? = '' OR scene_id = ?) AND (? = '' OR status = ?) ORDER BY seq DESC LIMIT ?");
    const std::string scene = f.scene_id.value_or("");
    const std::string status = f.status ? api::plan_state_name(*f.status) : "";
    q.bind(1, before).bind(2, before).bind(3, scene).bind(4, scene).bind(5, status).bind(6, status);
    q.bind(7, static_cast<std::int64_t>(limit));
    std::vector<StoredPlan> out;
    while (q.step())
      out.push_back({q.text(0), q.integer(1), q.text(2), stored_state(q.text(3)), q.text(4)});
    return out;
  }

  bool delete_plan(const std::string& id) override {
    std::lock_guard lock(mutex_);
    Statement(db_, "DELETE FROM plans WHERE id = ?").bind(1, id).step();
    return sqlite3_changes(db_) > 0;
  }

  std::vector<StoredPlan> unfinished_plans() override {
    std::lock_guard lock(mutex_);
    Statement q(db_,
                "SELECT id, seq, scene_id, status, resource FROM plans WHERE status IN ('queued', "
                "'running')");
    std::vector<StoredPlan> out;
    while (q.step())
      out.push_back({q.text(0), q.integer(1), q.text(2), stored_state(q.text(3)), q.text(4)});
    return out;
  }

  std::map<api::PlanState, long> plan_counts() override {
    std::lock_guard lock(mutex_);
    Statement q(db_, "SELECT status, COUNT(*) FROM plans GROUP BY status");
    std::map<api::PlanState, long> out;
    while (q.step()) out[stored_state(q.text(0))] = static_cast<long>(q.integer(1));
    return out;
  }

 private:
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

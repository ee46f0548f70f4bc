#include "server/store/pg_connection.h"

#include <stdexcept>

#include "server/store/store.h"

namespace mirsplan::server {

std::string PgResult::text(int row, int column) const {
  const char* value = PQgetvalue(result_.get(), row, column);
  return std::string(value, static_cast<std::size_t>(PQgetlength(result_.get(), row, column)));
}

long long PgResult::integer(int row, int column) const { return std::stoll(text(row, column)); }

namespace {

PGconn* connect_to(const std::string& url) {
  // expand_dbname: the first dbname is the whole URL; the later keys fill
  // in what the URL leaves out, so a URL's own connect_timeout wins.
  const char* keys[] = {"dbname", "connect_timeout", "application_name", nullptr};
  const char* values[] = {url.c_str(), "3", "mirsplan-server", nullptr};
  return PQconnectdbParams(keys, values, 1);
}

std::string first_line(const char* message) {
  std::string text = message ? message : "";
  if (const auto end = text.find('\n'); end != std::string::npos) text.resize(end);
  return text;
}

}  // namespace

PgConnection::PgConnection(const std::string& url) : conn_(connect_to(url), PQfinish) {
  if (!conn_) throw StoreUnavailable("postgresql: out of memory");
  if (PQstatus(conn_.get()) != CONNECTION_OK)
    throw StoreUnavailable("postgresql: " + first_line(PQerrorMessage(conn_.get())));
  // libpq prints notices (NOTICE: … already exists) and a dying server's FATAL
  // to stderr by default; the store reports what matters in its own errors.
  PQsetNoticeProcessor(
      conn_.get(), [](void*, const char*) {}, nullptr);
}

PgResult PgConnection::exec(const std::string& sql, const std::vector<PgParam>& params) {
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const PgParam& p : params) values.push_back(p ? p->c_str() : nullptr);
  // Without parameters, the simple protocol: a migration's several statements go as one.
  PGresult* raw = params.empty()
                      ? PQexec(conn_.get(), sql.c_str())
                      : PQexecParams(conn_.get(), sql.c_str(), static_cast<int>(values.size()),
                                     nullptr, values.data(), nullptr, nullptr, 0);
  PgResult result(raw);
  const ExecStatusType status = PQresultStatus(raw);
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
  const std::string message =
      "postgresql: " + first_line(raw ? PQresultErrorMessage(raw) : PQerrorMessage(conn_.get()));
  if (!healthy()) throw StoreUnavailable(message);
  // SQLSTATE class 08 (connection exception) and 57P (the server shutting
  // down or restarting): the database is going away, not the statement wrong.
  const char* state = raw ? PQresultErrorField(raw, PG_DIAG_SQLSTATE) : nullptr;
  if (state && (std::string(state).rfind("08", 0) == 0 || std::string(state).rfind("57P", 0) == 0))
    throw StoreUnavailable(message);
  throw std::runtime_error(message);
}

PgPool::Lease PgPool::borrow() {
  std::unique_lock lock(mutex_);
  returned_.wait(lock, [this] { return !idle_.empty() || open_ < size_; });
  if (!idle_.empty()) {
    auto conn = std::move(idle_.back());
    idle_.pop_back();
    return Lease(*this, std::move(conn));
  }
  ++open_;
  lock.unlock();
  try {
    return Lease(*this, std::make_unique<PgConnection>(url_));
  } catch (...) {
    {
      std::lock_guard relock(mutex_);
      --open_;
      returned_.notify_one();
    }
    drop_idle();
    throw;
  }
}

PgResult PgPool::Lease::exec(const std::string& sql, const std::vector<PgParam>& params) {
  try {
    return conn_->exec(sql, params);
  } catch (const StoreUnavailable&) {
    pool_.drop_idle();
    throw;
  }
}

void PgPool::drop_idle() {
  std::vector<std::unique_ptr<PgConnection>> closing;
  {
    std::lock_guard lock(mutex_);
    closing.swap(idle_);
    open_ -= static_cast<int>(closing.size());
  }
  returned_.notify_all();
}  // closed here, outside the lock

void PgPool::give_back(std::unique_ptr<PgConnection> conn) {
  std::lock_guard lock(mutex_);
  if (conn && conn->healthy())
    idle_.push_back(std::move(conn));
  else
    --open_;
  returned_.notify_one();
}

}  // namespace mirsplan::server

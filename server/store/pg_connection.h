// One libpq connection, its results, and a bounded pool of them. A
// connection that broke (the server went away) throws StoreUnavailable and
// is dropped by the pool; the next borrow connects anew.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <libpq-fe.h>

namespace mirsplan::server {

class PgResult {
 public:
  explicit PgResult(PGresult* result) : result_(result, PQclear) {}
  int rows() const { return PQntuples(result_.get()); }
  bool is_null(int row, int column) const { return PQgetisnull(result_.get(), row, column) != 0; }
  std::string text(int row, int column) const;
  long long integer(int row, int column) const;
  bool boolean(int row, int column) const { return text(row, column) == "t"; }

 private:
  std::unique_ptr<PGresult, void (*)(PGresult*)> result_;
};

// A text parameter, or SQL NULL.
using PgParam = std::optional<std::string>;

class PgConnection {
 public:
  // Throws StoreUnavailable when the server cannot be reached.
  explicit PgConnection(const std::string& url);
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // One statement with $1, $2, … parameters (text), or without any several
  // statements separated by semicolons. Throws StoreUnavailable
  // when the connection broke, std::runtime_error for any other failure.
  PgResult exec(const std::string& sql, const std::vector<PgParam>& params = {});
  bool healthy() const { return PQstatus(conn_.get()) == CONNECTION_OK; }
  PGconn* raw() { return conn_.get(); }

 private:
  std::unique_ptr<PGconn, void (*)(PGconn*)> conn_;
};

class PgPool {
 public:
  PgPool(std::string url, int size) : url_(std::move(url)), size_(size) {}

  // A connection for the scope of one call (or one transaction). A failed
  // connect closes the idle connections as well (the server went away).
  class Lease {
   public:
    Lease(PgPool& pool, std::unique_ptr<PgConnection> conn) : pool_(pool), conn_(std::move(conn)) {}
    ~Lease() { pool_.give_back(std::move(conn_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    // A statement on the lent connection. When it finds the server gone,
    // the pool's idle connections are closed too: they are as dead as this one.
    PgResult exec(const std::string& sql, const std::vector<PgParam>& params = {});
    PgConnection* operator->() { return conn_.get(); }

   private:
    PgPool& pool_;
    std::unique_ptr<PgConnection> conn_;
  };
  Lease borrow();
  // Closes the idle connections (after one failed: the server went away).
  void drop_idle();

 private:
  void give_back(std::unique_ptr<PgConnection> conn);
  const std::string url_;
  const int size_;
  std::mutex mutex_;
  std::condition_variable returned_;
  std::vector<std::unique_ptr<PgConnection>> idle_;
  int open_ = 0;  // idle and lent, under mutex_
};

}  // namespace mirsplan::server

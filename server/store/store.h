// Where scenes, jobs and the job queue live: SQLite in one file, the
// embedded default (sqlite_store.cpp), or PostgreSQL shared by several
// replicas (postgres_store.cpp). Records hold the exact JSON text the API
// serves, so a resource read after a restart, or on another replica, is the
// same byte for byte.
//
// The queue is the jobs' table itself (called `plans`, as it was before port
// searches joined it: a new name would need every deployed database moved).
// A worker claims a job with a lease that it renews while it runs; a job
// whose lease ran out (its replica died or stalled) is claimed again, with
// the next attempt number. Every write of a claimed job is fenced by that
// number, so a replica that lost its lease cannot overwrite the attempt that
// took over.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <mirsplan/api/resources.h>

#include "server/process/latency.h"

namespace mirsplan::server {

// The database cannot be reached (or went away mid-call); the HTTP layer
// answers 503 and the caller may retry.
class StoreUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StoredScene {
  std::string id;
  std::int64_t seq = 0;  // insertion order, for pagination (set by the store)
  std::string summary;   // the SceneSummary JSON text
  std::string document;  // the scene document JSON text
  // An imported scene's source surfaces (api::source_surfaces_text); empty
  // for none. Written by put_scene only: get_scene and list_scenes leave it
  // empty, as a scene's megabytes of meshes are read for fidelity alone.
  std::string sources{};
};

struct StoredJob {
  std::string id;
  std::int64_t seq = 0;
  std::string scene_id;
  api::PlanState status = api::PlanState::queued;  // stored as its name
  std::string resource;                            // the Plan JSON text
  int attempt = 0;                                 // the fence: claims so far
  bool cancel_requested = false;                   // DELETE reached a running plan
  std::string token_id{};  // who submitted it (auth.h token_id()); empty without auth
  api::JobKind kind = api::JobKind::plan;  // stored as job_kind_name()
};

// Plans and port searches share the table and the queue (and so its
// limits); a list is of one kind, or of both without `kind`.
struct JobFilter {
  std::optional<std::string> scene_id;
  std::optional<api::PlanState> status;
  std::optional<api::JobKind> kind;
};

// Jobs by kind and status (those with none are absent).
using JobCounts = std::map<std::pair<api::JobKind, api::PlanState>, long>;

// What a claim makes of the plan it took: `plan` arrives as stored (attempt
// not yet advanced); the edit sets status, resource and attempt to write.
using ClaimEdit = std::function<void(StoredJob& plan)>;

// How other replicas' writes reach this one: the plan id and whether the
// write put work on the queue. SQLite has no other writers and never calls it.
using ChangeListener = std::function<void(const std::string& plan_id, bool queued)>;

// A stream reads its plan at least every second; ten minutes is ample, and
// bounds the tombstones by the deletions of ten minutes.
constexpr double kTombstoneSeconds = 600;

class Store {
 public:
  virtual ~Store() = default;
  virtual void put_scene(StoredScene& scene) = 0;  // sets scene.seq
  virtual std::optional<StoredScene> get_scene(const std::string& id) = 0;
  virtual bool scene_exists(const std::string& id) = 0;  // without reading the document
  // The scene's sources text: nullopt when there is no such scene, "" when
  // it has none (uploaded as hulls, or stored before sources were kept).
  virtual std::optional<std::string> get_scene_sources(const std::string& id) = 0;
  // Newest first, those with seq < before (0: from the newest), at most `limit`.
  virtual std::vector<StoredScene> list_scenes(std::int64_t before, int limit) = 0;
  virtual bool delete_scene(const std::string& id) = 0;

  // A new plan (status queued, attempt 0); sets plan.seq. False, and nothing
  // stored, when its scene is not stored (deleted meanwhile): the check and
  // the insert are one statement, so a plan never outlives a scene it was
  // submitted for without being seen by the deletion's cancel.
  virtual bool insert_job(StoredJob& plan) = 0;
  virtual std::optional<StoredJob> get_job(const std::string& id) = 0;
  virtual std::vector<StoredJob> list_jobs(const JobFilter& filter, std::int64_t before,
                                           int limit) = 0;
  // Removes a plan that has ended; false when there is none (or it has not
  // ended). Its final status stays behind as a tombstone for
  // kTombstoneSeconds, so an event stream whose plan ended and was deleted
  // between two of its reads still ends with the right `end`.
  virtual bool delete_finished_job(const std::string& id) = 0;
  // The final status of a plan deleted in the last kTombstoneSeconds.
  virtual std::optional<api::PlanState> deleted_job_status(const std::string& id) = 0;
  // Plans whose stored status is queued or running.
  virtual std::vector<StoredJob> unfinished_jobs() = 0;
  virtual JobCounts job_counts() = 0;
  virtual long queued_count() = 0;
  // Queued and running plans submitted with this token (--max-plans-per-token).
  virtual long unfinished_count(const std::string& token_id) = 0;

  // Takes the oldest plan that is queued or running with a lapsed lease,
  // lets `edit` decide what it becomes, and writes that: a running plan with
  // a lease of `lease_seconds` held by `owner`, anything else without one.
  // One claim per plan at a time, across replicas.
  virtual std::optional<StoredJob> claim(const std::string& owner, double lease_seconds,
                                         const ClaimEdit& edit) = 0;
  // Writes plan.status and plan.resource if the stored row still has status
  // `expected` and attempt plan.attempt (the fence). A running plan's lease
  // is renewed for `lease_seconds`; a plan that is not running has none.
  // nullopt: the fence refused the write; otherwise whether a cancel was requested.
  virtual std::optional<bool> update_job(const StoredJob& plan, api::PlanState expected,
                                         double lease_seconds) = 0;
  // Asks the replica that runs the plan to cancel it; false if it is not running.
  virtual bool request_cancel(const std::string& id) = 0;
  // SQLite, at start: this process is the only one, so every lease in the file
  // belonged to a process that is gone. PostgreSQL: leases lapse on their own.
  virtual void release_all_leases() = 0;

  virtual void set_change_listener(ChangeListener listener) = 0;
  // True while other replicas' changes arrive as they happen (PostgreSQL's
  // LISTEN connection is up); waiters poll faster when they do not.
  virtual bool changes_are_pushed() const = 0;
  virtual const char* backend() const = 0;  // "sqlite" | "postgresql"
  // Round-trip times of the store's calls, by operation (for /metrics).
  const LatencyRecorder& latency() const { return latency_; }

 protected:
  LatencyRecorder latency_;
};

// Opens (creating) DIR/mirsplan.db in WAL mode, or an in-memory database for
// ":memory:". Throws std::runtime_error when it cannot.
std::unique_ptr<Store> open_sqlite_store(const std::string& data_dir);

// Connects to a postgresql:// URL (libpq's syntax) and migrates the schema;
// several replicas may start at once. Throws std::runtime_error when it cannot.
std::unique_ptr<Store> open_postgres_store(const std::string& url);

}  // namespace mirsplan::server

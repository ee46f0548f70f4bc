// Where scenes and plans live. The embedded default is SQLite (sqlite_store.cpp);
// a distributed backend for several replicas implements the same interface.
// Records hold the exact JSON text the API serves, so a resource read after a
// restart is the same, byte for byte.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mirsplan/api/resources.h>

namespace mirsplan::server {

struct StoredScene {
  std::string id;
  std::int64_t seq = 0;  // insertion order, for pagination (set by the store)
  std::string summary;   // the SceneSummary JSON text
  std::string document;  // the scene document JSON text
};

struct StoredPlan {
  std::string id;
  std::int64_t seq = 0;
  std::string scene_id;
  api::PlanState status = api::PlanState::queued;  // stored as its name
  std::string resource;                            // the Plan JSON text
};

struct PlanFilter {
  std::optional<std::string> scene_id;
  std::optional<api::PlanState> status;
};

class Store {
 public:
  virtual ~Store() = default;
  virtual void put_scene(StoredScene& scene) = 0;  // sets scene.seq
  virtual std::optional<StoredScene> get_scene(const std::string& id) = 0;
  // Newest first, those with seq < before (0: from the newest), at most `limit`.
  virtual std::vector<StoredScene> list_scenes(std::int64_t before, int limit) = 0;
  virtual bool delete_scene(const std::string& id) = 0;

  virtual void put_plan(StoredPlan& plan) = 0;  // insert or replace; sets plan.seq
  virtual std::optional<StoredPlan> get_plan(const std::string& id) = 0;
  virtual std::vector<StoredPlan> list_plans(const PlanFilter& filter, std::int64_t before,
                                             int limit) = 0;
  virtual bool delete_plan(const std::string& id) = 0;
  // Plans whose stored status is queued or running.
  virtual std::vector<StoredPlan> unfinished_plans() = 0;
  virtual std::map<api::PlanState, long> plan_counts() = 0;  // by status
};

// Opens (creating) DIR/mirsplan.db in WAL mode, or an in-memory database for
// ":memory:". Throws std::runtime_error when it cannot.
std::unique_ptr<Store> open_sqlite_store(const std::string& data_dir);

}  // namespace mirsplan::server

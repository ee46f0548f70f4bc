// The Store contract, the same for both backends: records byte for byte,
// pagination, the queue's claim order, leases that lapse, the attempt fence
// and cancel requests. SQLite always; PostgreSQL when MIRSPLAN_TEST_DATABASE
// names a server (CTest's store_postgres starts a throwaway cluster for it),
// each test in a database of its own.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "server/store/pg_connection.h"
#include "server/store/store.h"

namespace mirsplan::server {
namespace {

namespace fs = std::filesystem;
using api::PlanState;

StoredJob queued(const std::string& id, const std::string& scene = "sc_a") {
  return {id, 0, scene, PlanState::queued, "{\"id\":\"" + id + "\",\"status\":\"queued\"}"};
}

// Stores the plan, its scene first if the store lacks it.
void insert(Store& store, StoredJob plan) {
  if (!store.scene_exists(plan.scene_id)) {
    StoredScene scene{plan.scene_id, 0, "{}", "{}"};
    store.put_scene(scene);
  }
  ASSERT_TRUE(store.insert_job(plan)) << plan.id;
}

// The edit a worker makes: running, one attempt more.
void start(StoredJob& p) {
  p.status = PlanState::running;
  ++p.attempt;
  p.resource = "{\"id\":\"" + p.id + "\",\"attempt\":" + std::to_string(p.attempt) + "}";
}

struct Backend {
  const char* name;
  std::function<std::unique_ptr<Store>()> open;
};

class StoreContract : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override { store_ = GetParam().open(); }
  std::unique_ptr<Store> store_;
};

TEST_P(StoreContract, KeepsRecordsByteForByteAndPagesNewestFirst) {
  StoredScene a{"sc_a", 0, R"({"id":"sc_a","x":1.5})", R"({"objects":[]})"};
  StoredScene b{"sc_b", 0, R"({"id":"sc_b","é":"ü"})", "{}"};
  store_->put_scene(a);
  store_->put_scene(b);
  EXPECT_GT(b.seq, a.seq);
  EXPECT_EQ(store_->get_scene("sc_a")->document, R"({"objects":[]})");
  EXPECT_EQ(store_->get_scene("sc_b")->summary, R"({"id":"sc_b","é":"ü"})");
  const auto newest = store_->list_scenes(0, 1);
  ASSERT_EQ(newest.size(), 1u);
  EXPECT_EQ(newest[0].id, "sc_b");
  const auto older = store_->list_scenes(newest[0].seq, 10);
  ASSERT_EQ(older.size(), 1u);
  EXPECT_EQ(older[0].id, "sc_a");

  StoredJob p = queued("pl_1"), q = queued("pl_2", "sc_b");
  EXPECT_TRUE(store_->insert_job(p));
  EXPECT_TRUE(store_->insert_job(q));
  EXPECT_GT(q.seq, p.seq);
  // A plan for a scene the store does not have (deleted meanwhile) is not stored.
  StoredJob orphan = queued("pl_3", "sc_gone");
  EXPECT_FALSE(store_->insert_job(orphan));
  EXPECT_FALSE(store_->get_job("pl_3"));
  EXPECT_TRUE(store_->scene_exists("sc_a"));
  EXPECT_FALSE(store_->scene_exists("sc_gone"));
  EXPECT_EQ(store_->get_job("pl_1")->resource, p.resource);
  EXPECT_EQ(store_->get_job("pl_1")->attempt, 0);
  EXPECT_EQ(store_->queued_count(), 2);
  EXPECT_EQ(store_->list_jobs({std::string("sc_b"), std::nullopt, std::nullopt}, 0, 10).size(), 1u);
  EXPECT_EQ(store_->list_jobs({std::nullopt, PlanState::queued, std::nullopt}, 0, 10)[0].id,
            "pl_2");
  EXPECT_EQ(store_->list_jobs({}, q.seq, 10)[0].id, "pl_1");
  EXPECT_EQ(store_->job_counts(), (JobCounts{{{api::JobKind::plan, PlanState::queued}, 2}}));
  // A queued plan is not removable; a finished one is, once.
  EXPECT_FALSE(store_->delete_finished_job("pl_1"));
  StoredJob done = p;
  done.status = PlanState::cancelled;
  done.resource = R"({"status":"cancelled"})";
  ASSERT_TRUE(store_->update_job(done, PlanState::queued, 0));
  EXPECT_EQ(store_->get_job("pl_1")->resource, R"({"status":"cancelled"})");
  EXPECT_FALSE(store_->deleted_job_status("pl_1"));  // not deleted yet
  EXPECT_TRUE(store_->delete_finished_job("pl_1"));
  EXPECT_FALSE(store_->delete_finished_job("pl_1"));
  EXPECT_FALSE(store_->get_job("pl_1"));
  // The deleted plan's tombstone keeps its final status; the queued one has none.
  EXPECT_EQ(store_->deleted_job_status("pl_1"), std::optional(PlanState::cancelled));
  EXPECT_FALSE(store_->deleted_job_status("pl_2"));
  EXPECT_FALSE(store_->deleted_job_status("pl_9"));
  EXPECT_TRUE(store_->delete_scene("sc_a"));
  EXPECT_FALSE(store_->delete_scene("sc_a"));
  EXPECT_TRUE(store_->get_job("pl_2"));  // a plan outlives its scene
}

// An imported scene's sources are read only on their own: a scene's reads
// and lists stay as fast as before; "" is a scene without sources.
TEST_P(StoreContract, KeepsAnImportedScenesSourcesApartFromItsReads) {
  StoredScene imported{"sc_i", 0, "{}", "{}", "mirsplan-source-surfaces 1\nAQID"};
  StoredScene hulls{"sc_h", 0, "{}", "{}"};
  store_->put_scene(imported);
  store_->put_scene(hulls);
  EXPECT_EQ(store_->get_scene_sources("sc_i"), "mirsplan-source-surfaces 1\nAQID");
  EXPECT_EQ(store_->get_scene_sources("sc_h"), "");
  EXPECT_EQ(store_->get_scene_sources("sc_gone"), std::nullopt);
  EXPECT_EQ(store_->get_scene("sc_i")->sources, "");
  for (const StoredScene& scene : store_->list_scenes(0, 10)) EXPECT_EQ(scene.sources, "");
  // They go with the scene's row.
  EXPECT_TRUE(store_->delete_scene("sc_i"));
  EXPECT_EQ(store_->get_scene_sources("sc_i"), std::nullopt);
}

TEST_P(StoreContract, ClaimsOldestFirstOncePerPlanAndFencesEveryWrite) {
  for (const char* id : {"pl_1", "pl_2"}) insert(*store_, queued(id));
  const auto first = store_->claim("replica-a", 30, start);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, "pl_1");
  EXPECT_EQ(first->attempt, 1);
  EXPECT_EQ(store_->get_job("pl_1")->status, PlanState::running);
  EXPECT_EQ(store_->get_job("pl_1")->resource, R"({"id":"pl_1","attempt":1})");
  EXPECT_EQ(store_->claim("replica-b", 30, start)->id, "pl_2");
  EXPECT_FALSE(store_->claim("replica-b", 30, start));  // both held
  EXPECT_EQ(store_->queued_count(), 0);

  // The holder's heartbeat renews and carries progress; a cancel request shows in it.
  StoredJob beat = *first;
  beat.resource = R"({"id":"pl_1","progress":7})";
  EXPECT_EQ(store_->update_job(beat, PlanState::running, 30), std::optional<bool>(false));
  EXPECT_TRUE(store_->request_cancel("pl_1"));
  EXPECT_EQ(store_->update_job(beat, PlanState::running, 30), std::optional<bool>(true));
  EXPECT_FALSE(store_->request_cancel("pl_9"));

  // A stale attempt number is refused, and changes nothing.
  StoredJob stale = beat;
  stale.attempt = 0;
  stale.status = PlanState::succeeded;
  stale.resource = "{}";
  EXPECT_FALSE(store_->update_job(stale, PlanState::running, 0));
  EXPECT_EQ(store_->get_job("pl_1")->resource, R"({"id":"pl_1","progress":7})");
  // The final write ends the lease: the plan is not claimable again.
  StoredJob end = beat;
  end.status = PlanState::succeeded;
  end.resource = R"({"done":true})";
  EXPECT_TRUE(store_->update_job(end, PlanState::running, 0));
  EXPECT_FALSE(store_->update_job(end, PlanState::running, 0));  // already ended
  EXPECT_FALSE(store_->request_cancel("pl_1"));
  EXPECT_FALSE(store_->claim("replica-b", 30, start));
}

TEST_P(StoreContract, ALapsedLeaseIsClaimedAgainAndTheOldAttemptIsFencedOut) {
  insert(*store_, queued("pl_1"));
  const auto first = store_->claim("replica-a", 0.3, start);
  ASSERT_TRUE(first);
  EXPECT_FALSE(store_->claim("replica-b", 0.3, start));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // replica-a stopped beating
  bool was_running = false;
  const auto second = store_->claim("replica-b", 30, [&](StoredJob& plan) {
    was_running = plan.status == PlanState::running;
    EXPECT_EQ(plan.attempt, 1);  // as stored: the edit advances it
    start(plan);
  });
  ASSERT_TRUE(second);
  EXPECT_TRUE(was_running);
  EXPECT_EQ(second->attempt, 2);
  // replica-a wakes up: neither its heartbeat nor its result gets in.
  StoredJob late = *first;
  late.resource = R"({"late":true})";
  EXPECT_FALSE(store_->update_job(late, PlanState::running, 30));
  late.status = PlanState::succeeded;
  EXPECT_FALSE(store_->update_job(late, PlanState::running, 0));
  StoredJob end = *second;
  end.status = PlanState::succeeded;
  end.resource = R"({"attempt":2,"done":true})";
  EXPECT_TRUE(store_->update_job(end, PlanState::running, 0));
  EXPECT_EQ(store_->get_job("pl_1")->resource, R"({"attempt":2,"done":true})");
  EXPECT_EQ(store_->get_job("pl_1")->attempt, 2);
}

TEST_P(StoreContract, AClaimEditMayEndThePlanInsteadOfRunningIt) {
  insert(*store_, queued("pl_1"));
  const auto ended = store_->claim("replica-a", 30, [](StoredJob& plan) {
    plan.status = PlanState::failed;
    plan.resource = R"({"status":"failed"})";
  });
  ASSERT_TRUE(ended);
  EXPECT_EQ(store_->get_job("pl_1")->status, PlanState::failed);
  EXPECT_FALSE(store_->claim("replica-a", 30, start));
  EXPECT_TRUE(store_->delete_finished_job("pl_1"));
  EXPECT_EQ(store_->deleted_job_status("pl_1"), std::optional(PlanState::failed));
}

// --------------------------------------------------------------- backends

std::unique_ptr<Store> open_sqlite_memory() { return open_sqlite_store(":memory:"); }

// Port searches share the table and the queue: a list is of one kind, the
// queue's counts and claims take both, and a row keeps its kind.
TEST_P(StoreContract, PlansAndPortSearchesShareTheQueueAndListApart) {
  insert(*store_, queued("pl_1"));
  StoredJob search = queued("ps_1");
  search.kind = api::JobKind::port_search;
  insert(*store_, search);
  insert(*store_, queued("pl_2"));
  const auto ids = [&](std::optional<api::JobKind> kind) {
    std::vector<std::string> out;
    for (const StoredJob& p : store_->list_jobs({std::nullopt, std::nullopt, kind}, 0, 10))
      out.push_back(p.id);
    return out;
  };
  EXPECT_EQ(ids(api::JobKind::plan), (std::vector<std::string>{"pl_2", "pl_1"}));
  EXPECT_EQ(ids(api::JobKind::port_search), (std::vector<std::string>{"ps_1"}));
  EXPECT_EQ(ids(std::nullopt), (std::vector<std::string>{"pl_2", "ps_1", "pl_1"}));
  EXPECT_EQ(store_->queued_count(), 3);
  // Counted by kind and status, as /metrics shows them.
  EXPECT_EQ(store_->job_counts(), (JobCounts{{{api::JobKind::plan, PlanState::queued}, 2},
                                             {{api::JobKind::port_search, PlanState::queued}, 1}}));
  EXPECT_EQ(store_->get_job("ps_1")->kind, api::JobKind::port_search);
  EXPECT_EQ(store_->get_job("pl_1")->kind, api::JobKind::plan);
  // Oldest first, whatever the kind.
  std::vector<std::string> claimed;
  for (int i = 0; i < 3; ++i) {
    const auto c = store_->claim("here", 30, start);
    ASSERT_TRUE(c);
    claimed.push_back(c->id);
    EXPECT_EQ(c->kind, c->id == "ps_1" ? api::JobKind::port_search : api::JobKind::plan);
  }
  EXPECT_EQ(claimed, (std::vector<std::string>{"pl_1", "ps_1", "pl_2"}));
  EXPECT_EQ(store_->job_counts(),
            (JobCounts{{{api::JobKind::plan, PlanState::running}, 2},
                       {{api::JobKind::port_search, PlanState::running}, 1}}));
}

INSTANTIATE_TEST_SUITE_P(Sqlite, StoreContract,
                         ::testing::Values(Backend{"sqlite", open_sqlite_memory}),
                         [](const auto& info) { return std::string(info.param.name); });

// A database of its own per test, on the server MIRSPLAN_TEST_DATABASE names.
std::unique_ptr<Store> open_fresh_postgres() {
  const std::string server = std::getenv("MIRSPLAN_TEST_DATABASE");
  std::mt19937_64 random(std::random_device{}());
  const std::string name = "mirsplan_test_" + std::to_string(random() % 1000000000000ULL);
  PgConnection admin(server);
  admin.exec("CREATE DATABASE " + name);
  const auto slash = server.rfind('/');
  const auto query = server.find('?', slash);
  const std::string url =
      server.substr(0, slash + 1) + name + (query == std::string::npos ? "" : server.substr(query));
  return open_postgres_store(url);
}

// Instantiated only with a server to test against (none: no tests, never a skipped one).
std::vector<Backend> postgres_backends() {
  if (!std::getenv("MIRSPLAN_TEST_DATABASE")) return {};
  return {Backend{"postgresql", open_fresh_postgres}};
}

INSTANTIATE_TEST_SUITE_P(Postgres, StoreContract, ::testing::ValuesIn(postgres_backends()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SqliteStore, KeepsRecordsAndTheLeaseColumnsAcrossReopening) {
  const fs::path dir = fs::temp_directory_path() / ("mirsplan-store-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    auto store = open_sqlite_store(dir.string());
    insert(*store, queued("pl_1"));
    ASSERT_TRUE(store->claim("gone", 3600, start));
  }
  auto store = open_sqlite_store(dir.string());
  EXPECT_EQ(store->get_job("pl_1")->attempt, 1);
  // Held by a process that is gone: nobody may take it until the leases are released.
  EXPECT_FALSE(store->claim("next", 30, start));
  store->release_all_leases();
  const auto again = store->claim("next", 30, start);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->attempt, 2);
  fs::remove_all(dir);
}

TEST(SqliteStore, MemoryStoreWritesNoFile) {
  const auto before = fs::current_path();
  auto store = open_sqlite_store(":memory:");
  StoredScene s{"sc_m", 0, "{}", "{}"};
  store->put_scene(s);
  EXPECT_TRUE(store->get_scene("sc_m"));
  EXPECT_FALSE(fs::exists(before / ":memory:"));
}

}  // namespace
}  // namespace mirsplan::server

// The job service on its own, with its worker threads: plans run on the
// workers, a queued plan is cancelled in the queue, running ones are
// cancelled with their best-so-far result, and a plan run by the service
// gives the core's result bit for bit. Under TSan (tests/sanitizers.sh) this
// is the test of the server's locking.
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/resources.h>
#include <mirsplan/planner.h>
#include <mirsplan/synthetic_scene.h>

#include "server/jobs/job_service.h"
#include "server/process/log.h"
#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

namespace mirsplan::server {
namespace {

// A deadline only so that a broken service fails the test instead of hanging it.
constexpr auto kPatience = std::chrono::seconds(120);

api::PlanResource queued_plan(const std::string& id, const PlanRequest& request) {
  api::PlanResource plan;
  plan.id = id;
  plan.scene_id = "sc_1";
  plan.status = api::PlanState::queued;
  plan.request = api::plan_request_to_json(request);
  plan.created_at = "2026-12-17T00:00:00Z";
  return plan;
}

api::json stored(Store& store, const std::string& id) {
  return api::parse_json_text(store.get_job(id)->resource);
}

api::PlanState status_of(Store& store, const std::string& id) { return store.get_job(id)->status; }

// Until the plan is planning (the heartbeat stored progress), or the patience
// runs out. A plan cancelled between its claim and its first evaluation ends
// with no result at all, so the test waits for the evaluations.
bool wait_running(Store& store, const std::string& id) {
  const auto until = std::chrono::steady_clock::now() + kPatience;
  while (std::chrono::steady_clock::now() < until) {
    const api::PlanState status = status_of(store, id);
    if (status == api::PlanState::running && stored(store, id)["progress"]["evaluations"] > 0)
      return true;
    if (api::is_final(status)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

class JobServiceTest : public ::testing::Test {
 protected:
  JobServiceTest() : abdomen_(make_synthetic_abdomen({})) {
    // As main() does, before any thread: spdlog's registry is made on first use.
    static const bool logging = (configure_logging("text"), true);
    (void)logging;
    // Stored too: a cached scene is served only while the store has it.
    StoredScene record{"sc_1", 0, "{}", "{}"};
    store_->put_scene(record);
    scenes_.add("sc_1", std::make_shared<const Scene>(Scene::build(abdomen_.scene)));
    request_ = abdomen_.request;
    request_.steps = 30;
    request_.optimizer.max_evaluations = 300;
    // The most the request document allows: minutes of work, ended by cancels.
    endless_ = request_;
    endless_.optimizer.max_evaluations = 10'000'000;
    endless_.optimizer.restarts = 1000;
  }

  SyntheticAbdomen abdomen_;
  PlanRequest request_, endless_;
  std::unique_ptr<Store> store_ = open_sqlite_store(":memory:");
  SceneRegistry scenes_{*store_, std::size_t(1) << 30};
};

TEST_F(JobServiceTest, CancelsQueuedAndRunningPlansThenRunsOneAsTheCoreDoes) {
  JobService service(*store_, scenes_, {2, 600, 8, 0, 30, 3, "test"});
  service.start();
  // Two plans with no end of their own fill both workers; a third waits in the queue.
  const PlanRequest& endless = endless_;
  ASSERT_EQ(service.submit(queued_plan("pl_a", endless)), JobService::Submitted::ok);
  ASSERT_EQ(service.submit(queued_plan("pl_b", endless)), JobService::Submitted::ok);
  ASSERT_TRUE(wait_running(*store_, "pl_a"));
  ASSERT_TRUE(wait_running(*store_, "pl_b"));
  ASSERT_EQ(service.submit(queued_plan("pl_q", endless)), JobService::Submitted::ok);
  EXPECT_EQ(store_->queued_count(), 1);
  EXPECT_EQ(stored(*store_, "pl_a")["attempts"], 1);
  EXPECT_EQ(stored(*store_, "pl_q")["attempts"], 0);

  // Cancelled in the queue: it ends at once, without ever running.
  EXPECT_EQ(service.cancel("pl_q").kind, JobService::Cancelled::cancelling);
  EXPECT_EQ(status_of(*store_, "pl_q"), api::PlanState::cancelled);
  EXPECT_TRUE(stored(*store_, "pl_q")["started_at"].is_null());
  // Running ones end within a cost evaluation, keeping their best so far.
  for (const char* id : {"pl_a", "pl_b"}) {
    EXPECT_EQ(service.cancel(id).kind, JobService::Cancelled::cancelling);
    ASSERT_TRUE(service.wait(id, std::chrono::steady_clock::now() + kPatience));
    EXPECT_EQ(status_of(*store_, id), api::PlanState::cancelled);
    const api::json result = stored(*store_, id)["result"];
    ASSERT_TRUE(result.is_object()) << id;
    EXPECT_LE(result["cost"].get<double>(), result["initial_cost"].get<double>());
  }
  EXPECT_EQ(service.cancel("pl_a").kind, JobService::Cancelled::finished);
  EXPECT_EQ(service.cancel("pl_zz").kind, JobService::Cancelled::not_found);

  // A plan on the service's two workers gives the serial core's result.
  ASSERT_EQ(service.submit(queued_plan("pl_c", request_)), JobService::Submitted::ok);
  ASSERT_TRUE(service.wait("pl_c", std::chrono::steady_clock::now() + kPatience));
  EXPECT_EQ(status_of(*store_, "pl_c"), api::PlanState::succeeded);
  const PlanResult serial = plan(*scenes_.get("sc_1"), request_);
  const api::json c = stored(*store_, "pl_c");
  EXPECT_EQ(c["result"]["cost"].get<double>(), serial.cost);
  EXPECT_EQ(c["progress"]["evaluations"].get<long>(), serial.evaluations);
  EXPECT_EQ(c["attempts"], 1);

  // A scene deleted between the route's check and the insert: nothing is stored.
  api::PlanResource orphan = queued_plan("pl_orphan", request_);
  orphan.scene_id = "sc_deleted";
  EXPECT_EQ(service.submit(orphan), JobService::Submitted::scene_gone);
  EXPECT_FALSE(store_->get_job("pl_orphan"));

  service.shutdown(std::chrono::seconds(0));
  EXPECT_EQ(service.submit(queued_plan("pl_d", request_)), JobService::Submitted::shutting_down);
  const auto counters = service.counters();
  EXPECT_EQ(counters.attempts, 3u);
  EXPECT_EQ(counters.rescues, 0u);
  EXPECT_EQ(counters.leases_lost, 0u);
}

// --max-plans-per-token: queued and running plans count against their token,
// in the store (so across replicas); other tokens and anonymous callers are not held up.
TEST_F(JobServiceTest, HoldsEachTokenToItsPlansQueuedOrRunning) {
  JobService service(*store_, scenes_, {1, 600, 8, 2, 30, 3, "test"});
  service.start();
  const PlanRequest& endless = endless_;
  using S = JobService::Submitted;
  EXPECT_EQ(service.submit(queued_plan("pl_1", endless), "tk_a"), S::ok);
  EXPECT_EQ(service.submit(queued_plan("pl_2", endless), "tk_a"), S::ok);
  ASSERT_TRUE(wait_running(*store_, "pl_1"));  // one running, one queued: both count
  EXPECT_EQ(service.submit(queued_plan("pl_3", request_), "tk_a"), S::token_full);
  EXPECT_FALSE(store_->get_job("pl_3"));
  EXPECT_EQ(service.submit(queued_plan("pl_4", request_), "tk_b"), S::ok);
  EXPECT_EQ(service.submit(queued_plan("pl_5", request_)), S::ok);  // no auth, no token
  EXPECT_EQ(store_->unfinished_count("tk_a"), 2);
  // One ends: the token may submit again.
  EXPECT_EQ(service.cancel("pl_2").kind, JobService::Cancelled::cancelling);
  EXPECT_EQ(store_->unfinished_count("tk_a"), 1);
  EXPECT_EQ(service.submit(queued_plan("pl_6", request_), "tk_a"), S::ok);
  for (const char* id : {"pl_1", "pl_6"}) (void)service.cancel(id);
  service.shutdown(std::chrono::seconds(0));
}

// A plan whose scene is deleted before a worker starts it ends cancelled,
// as the deletion's cancel would have it, not failed (found by tests/soak:
// the cancel had not reached the worker yet).
TEST_F(JobServiceTest, APlanWhoseSceneIsGoneEndsCancelled) {
  StoredJob p{"pl_orphan", 0, "sc_1", api::PlanState::queued,
              api::plan_resource_to_json(queued_plan("pl_orphan", request_)).dump()};
  ASSERT_TRUE(store_->insert_job(p));
  ASSERT_TRUE(store_->delete_scene("sc_1"));  // the deletion's cancel is not sent
  JobService service(*store_, scenes_, {1, 600, 8, 0, 30, 3, "test"});
  service.start();
  ASSERT_TRUE(service.wait("pl_orphan", std::chrono::steady_clock::now() + kPatience));
  const api::json orphan = stored(*store_, "pl_orphan");
  EXPECT_EQ(orphan["status"], "cancelled");
  EXPECT_TRUE(orphan["error"].is_null());
  EXPECT_TRUE(orphan["result"].is_null());
  EXPECT_EQ(orphan["attempts"], 1);
  service.shutdown(std::chrono::seconds(0));
}

// Plans a dead process left behind: each is run again up to max_attempts,
// then ends failed: interrupted.
TEST_F(JobServiceTest, ReRunsWhatADeadProcessLeftUpToMaxAttempts) {
  const auto claim_as_dead = [&] {
    return store_->claim("dead", 3600, [](StoredJob& plan) {
      plan.status = api::PlanState::running;
      ++plan.attempt;
      api::json r = api::parse_json_text(plan.resource);
      r["status"] = "running", r["attempts"] = plan.attempt;
      r["started_at"] = "2026-12-17T00:00:01Z";
      plan.resource = r.dump();
    });
  };
  const auto insert = [&](const std::string& id) {
    StoredJob p{id, 0, "sc_1", api::PlanState::queued,
                api::plan_resource_to_json(queued_plan(id, request_)).dump()};
    ASSERT_TRUE(store_->insert_job(p));
  };
  // pl_spent started twice, pl_once once; a claim takes the oldest claimable plan.
  insert("pl_spent");
  ASSERT_EQ(claim_as_dead()->id, "pl_spent");
  store_->release_all_leases();
  ASSERT_EQ(claim_as_dead()->attempt, 2);
  insert("pl_once");
  ASSERT_EQ(claim_as_dead()->id, "pl_once");
  store_->release_all_leases();
  JobService service(*store_, scenes_, {1, 600, 1, 0, 30, 2, "next"});
  service.start();
  for (const char* id : {"pl_once", "pl_spent"})
    ASSERT_TRUE(service.wait(id, std::chrono::steady_clock::now() + kPatience)) << id;
  const api::json once = stored(*store_, "pl_once"), spent = stored(*store_, "pl_spent");
  EXPECT_EQ(once["status"], "succeeded");
  EXPECT_EQ(once["attempts"], 2);
  EXPECT_EQ(once["result"]["cost"].get<double>(), plan(*scenes_.get("sc_1"), request_).cost);
  EXPECT_EQ(spent["status"], "failed");
  EXPECT_EQ(spent["attempts"], 2);
  EXPECT_EQ(spent["error"]["reason"], "interrupted");
  EXPECT_TRUE(spent["result"].is_null());
  EXPECT_EQ(service.counters().rescues, 1u);
  EXPECT_EQ(service.counters().interrupted, 1u);
}

}  // namespace
}  // namespace mirsplan::server

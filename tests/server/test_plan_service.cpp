// The plan service on its own, with its worker threads: plans run on the
// workers, a queued plan is cancelled in the queue, running ones are
// cancelled with their best-so-far result, and a plan run by the service
// gives the core's result bit for bit. Under TSan (tests/sanitizers.sh) this
// is the test of the server's locking.
#include <chrono>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/resources.h>
#include <mirsplan/planner.h>
#include <mirsplan/synthetic_scene.h>

#include "server/job_queue.h"
#include "server/plan_service.h"
#include "server/scene_registry.h"
#include "server/store.h"

namespace mirsplan::server {
namespace {

// A deadline only so that a broken service fails the test instead of hanging it.
constexpr auto kPatience = std::chrono::seconds(120);

std::shared_ptr<LivePlan> live_plan(const std::string& id, const PlanRequest& request) {
  auto plan = std::make_shared<LivePlan>();
  plan->request = request;
  plan->resource.id = id;
  plan->resource.scene_id = "sc_1";
  plan->resource.status = api::PlanState::queued;
  plan->resource.request = api::plan_request_to_json(request);
  return plan;
}

api::PlanState status_of(LivePlan& plan) {
  std::lock_guard lock(plan.mutex);
  return plan.resource.status;
}

bool wait_running(LivePlan& plan) {
  std::unique_lock lock(plan.mutex);
  return plan.changed.wait_for(lock, kPatience,
                               [&] { return plan.resource.status == api::PlanState::running; });
}

class PlanServiceTest : public ::testing::Test {
 protected:
  PlanServiceTest() : abdomen_(make_synthetic_abdomen({})) {
    scenes_.add("sc_1", std::make_shared<const Scene>(Scene::build(abdomen_.scene)));
    request_ = abdomen_.request;
    request_.steps = 30;
    request_.optimizer.max_evaluations = 300;
  }

  SyntheticAbdomen abdomen_;
  PlanRequest request_;
  std::unique_ptr<Store> store_ = open_sqlite_store(":memory:");
  SceneRegistry scenes_{*store_};
  InProcessQueue queue_{8};
};

TEST_F(PlanServiceTest, CancelsQueuedAndRunningPlansThenRunsOneAsTheCoreDoes) {
  PlanService service(*store_, scenes_, queue_, {2, 600});
  service.start();
  // Two plans with no end of their own fill both workers; a third waits in the queue.
  PlanRequest endless = request_;
  endless.optimizer.max_evaluations = 1'000'000'000;
  endless.optimizer.restarts = 1'000'000'000;  // multistart never runs out of idle rounds
  const auto a = live_plan("pl_a", endless), b = live_plan("pl_b", endless),
             q = live_plan("pl_q", endless);
  ASSERT_EQ(service.submit(a), PlanService::Submitted::ok);
  ASSERT_EQ(service.submit(b), PlanService::Submitted::ok);
  ASSERT_TRUE(wait_running(*a));
  ASSERT_TRUE(wait_running(*b));
  ASSERT_EQ(service.submit(q), PlanService::Submitted::ok);
  EXPECT_EQ(service.queue_depth(), 1u);

  // Cancelled in the queue: it ends at once, without ever running.
  EXPECT_EQ(service.cancel("pl_q").kind, PlanService::Cancelled::cancelling);
  EXPECT_EQ(status_of(*q), api::PlanState::cancelled);
  EXPECT_FALSE(q->resource.started_at);
  EXPECT_FALSE(service.live("pl_q"));
  // Running ones end within a cost evaluation, keeping their best so far.
  for (const auto& p : {a, b}) {
    EXPECT_EQ(service.cancel(p->resource.id).kind, PlanService::Cancelled::cancelling);
    ASSERT_TRUE(service.wait(p, std::chrono::steady_clock::now() + kPatience));
    EXPECT_EQ(status_of(*p), api::PlanState::cancelled);
    ASSERT_TRUE(p->resource.result);
    EXPECT_LE((*p->resource.result)["cost"].get<double>(),
              (*p->resource.result)["initial_cost"].get<double>());
  }
  EXPECT_EQ(service.cancel("pl_a").kind, PlanService::Cancelled::finished);

  // A plan on the service's two workers gives the serial core's result.
  const auto c = live_plan("pl_c", request_);
  ASSERT_EQ(service.submit(c), PlanService::Submitted::ok);
  ASSERT_TRUE(service.wait(c, std::chrono::steady_clock::now() + kPatience));
  EXPECT_EQ(status_of(*c), api::PlanState::succeeded);
  const PlanResult serial = plan(*scenes_.get("sc_1"), request_);
  ASSERT_TRUE(c->resource.result);
  EXPECT_EQ((*c->resource.result)["cost"].get<double>(), serial.cost);
  EXPECT_EQ(c->resource.progress.evaluations, serial.evaluations);
  // Every record reached the store in its final state.
  for (const char* id : {"pl_a", "pl_b", "pl_q"})
    EXPECT_EQ(store_->get_plan(id)->status, api::PlanState::cancelled) << id;
  EXPECT_EQ(store_->get_plan("pl_c")->status, api::PlanState::succeeded);

  service.shutdown(std::chrono::seconds(0));
  EXPECT_EQ(service.submit(live_plan("pl_d", request_)), PlanService::Submitted::shutting_down);
}

}  // namespace
}  // namespace mirsplan::server

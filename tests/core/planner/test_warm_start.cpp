// A warm start (PlanRequest::initial_control_points): the plan begins at the
// given curve, so its initial cost is that curve's G and it never ends above it.
#include <stdexcept>

#include <gtest/gtest.h>

#include <mirsplan/planner.h>

#include "tests/support/synthetic_plans.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

class WarmStart : public test::SyntheticAbdomenPlans {
 protected:
  static PlanRequest request() { return SyntheticAbdomenPlans::request(300); }
  // G of a curve, by evaluate(): the cost the plan must start from.
  static double cost_of(const PlanRequest& r, const std::vector<Vec3>& control_points) {
    EvaluateRequest e;
    e.entry_point = r.entry_point;
    e.probe = r.probe;
    e.engine = r.engine;
    e.control_points = control_points;
    e.steps = r.steps;
    return evaluate(*scene_, e).cost;
  }
};

TEST_P(WarmStart, FromAPreviousResultStartsAtItsCostAndNeverEndsAbove) {
  const PlanResult cold = plan(*scene_, request());
  PlanRequest warm = request();
  warm.initial_control_points = cold.control_points;
  const PlanResult p = plan(*scene_, warm);
  EXPECT_EQ(p.status, PlanStatus::succeeded);
  EXPECT_DOUBLE_EQ(p.initial_cost, cold.cost);
  EXPECT_LE(p.cost, cold.cost);
  ASSERT_FALSE(p.convergence.empty());
  EXPECT_EQ(p.convergence.front().cost, p.initial_cost);  // x0 is evaluated first
}

TEST_P(WarmStart, MovedGoalStartsAtTheCostOfTheGivenCurve) {
  const PlanResult cold = plan(*scene_, request());
  PlanRequest warm = request();
  warm.goal += Vec3(3, -4, 0);  // 5 mm
  ASSERT_TRUE(warm.bounding_box.contains(warm.goal));
  warm.initial_control_points = cold.control_points;
  warm.initial_control_points.back() = warm.goal;
  const double given = cost_of(warm, warm.initial_control_points);
  EXPECT_NE(given, cold.cost);  // the moved goal changes the curve
  const PlanResult p = plan(*scene_, warm);
  EXPECT_DOUBLE_EQ(p.initial_cost, given);
  EXPECT_LE(p.cost, given);
  EXPECT_EQ(p.control_points.back(), warm.goal);
  for (const Vec3& c : p.control_points)
    EXPECT_TRUE(warm.bounding_box.contains(c)) << c.transpose();
}

TEST_P(WarmStart, ReplacesTheSeededRandomCurve) {
  // With a warm start the seed no longer draws x0: two seeds start at the same cost.
  PlanRequest warm = request();
  const PlanResult cold = plan(*scene_, warm);
  warm.initial_control_points = cold.control_points;
  warm.optimizer.max_evaluations = 1;
  const PlanResult a = plan(*scene_, warm);
  warm.optimizer.seed = 99;
  const PlanResult b = plan(*scene_, warm);
  EXPECT_EQ(a.initial_cost, b.initial_cost);
  EXPECT_EQ(a.control_points, cold.control_points);  // one evaluation: x0 is the answer
}

TEST_P(WarmStart, SameRequestSameResultOnAnyThreadCount) {
  PlanRequest warm = request();
  warm.initial_control_points = plan(*scene_, warm).control_points;
  warm.initial_control_points.back() = warm.goal + Vec3(0, 0, 5);
  warm.goal = warm.initial_control_points.back();
  const PlanResult serial = plan(*scene_, warm);
  const test::ThreadRunner runner(3);
  RunControl callbacks;
  callbacks.runner = &runner;
  const PlanResult threaded = plan(*scene_, warm, callbacks);
  EXPECT_EQ(serial.control_points, threaded.control_points);
  EXPECT_EQ(serial.cost, threaded.cost);
}

TEST_P(WarmStart, InteriorPointsOutsideTheBoxAreClamped) {
  PlanRequest warm = request();
  warm.optimizer.max_evaluations = 1;
  std::vector<Vec3> points = {warm.start};
  for (int i = 1; i < warm.degree; ++i) points.push_back(warm.bounding_box.max + Vec3(50, 50, 50));
  points.push_back(warm.goal);
  warm.initial_control_points = points;
  const PlanResult p = plan(*scene_, warm);
  for (int i = 1; i < warm.degree; ++i) EXPECT_EQ(p.control_points[i], warm.bounding_box.max);
  EXPECT_DOUBLE_EQ(p.initial_cost, cost_of(warm, p.control_points));
}

TEST_P(WarmStart, WrongCountOrEndsAreRejected) {
  PlanRequest warm = request();
  const PlanResult cold = plan(*scene_, warm);
  warm.initial_control_points = cold.control_points;
  warm.initial_control_points.pop_back();
  EXPECT_THROW(plan(*scene_, warm), std::invalid_argument);
  warm.initial_control_points = cold.control_points;
  warm.initial_control_points.front() += Vec3(0, 0, 1e-6);
  EXPECT_THROW(plan(*scene_, warm), std::invalid_argument);
  warm.initial_control_points = cold.control_points;
  warm.goal += Vec3(1, 0, 0);
  EXPECT_THROW(plan(*scene_, warm), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Methods, WarmStart, ::testing::Values("multistart", "nelder-mead"));

}  // namespace
}  // namespace mirsplan

#include <cmath>

#include <gtest/gtest.h>

#include <mirsplan/port_search.h>

#include "tests/support/point_clouds.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

using test::box_points;

// Two organs over the target with a 10 mm gap between them along the plane
// x = 0: "left" [-60,-5] x [-60,60] x [20,60] and "right" [5,60] x ... .
// The target is at the origin, the wall the plane z = 100 (outward +z).
Scene gap_scene() {
  SceneSpec spec;
  ObjectSpec left{"left", 2.0, std::nullopt, {}};
  left.parts.push_back({box_points(Vec3(-60, -60, 20), Vec3(-5, 60, 60))});
  ObjectSpec right{"right", 3.0, 4.0, {}};
  right.parts.push_back({box_points(Vec3(5, -60, 20), Vec3(60, 60, 60))});
  spec.objects = {left, right};
  return Scene::build(spec);
}

// Candidates on the wall at x, y in {-40, -20, 0, 20, 40}.
PortSearchRequest wall_request() {
  PortSearchRequest r;
  r.goal = Vec3(0, 0, 0);
  for (int ix = -2; ix <= 2; ++ix)
    for (int iy = -2; iy <= 2; ++iy)
      r.candidates.push_back({Vec3(20.0 * ix, 20.0 * iy, 100), Vec3(0, 0, 1)});
  r.top = 3;
  r.plan.degree = 3;
  r.plan.steps = 20;
  r.plan.bounding_box = Box{Vec3(-100, -100, -10), Vec3(100, 100, 110)};
  r.plan.probe.radius = 1.0;
  r.plan.optimizer.max_evaluations = 300;
  r.plan.optimizer.seed = 7;
  return r;
}

int count(const PortSearchResult& r, PortOutcome outcome) {
  int n = 0;
  for (const auto& c : r.candidates) n += c.outcome == outcome;
  return n;
}

TEST(PortSearch, StartAndAngleAndLengthOfEachCandidate) {
  PortSearchRequest request = wall_request();
  request.max_angle = 90;
  const PortSearchResult result = search_ports(gap_scene(), request);
  ASSERT_EQ(result.candidates.size(), 25u);
  const PortCandidateResult& c = result.candidates[24];  // (40, 40, 100)
  const double length = std::sqrt(40.0 * 40 + 40 * 40 + 100 * 100);
  EXPECT_DOUBLE_EQ(c.length, length);
  EXPECT_NEAR(*c.angle, std::acos(100.0 / length) * 180 / M_PI, 1e-12);
  EXPECT_NEAR((c.start - (Vec3(40, 40, 100) - 15.0 / length * Vec3(40, 40, 100))).norm(), 0, 1e-12);
  EXPECT_EQ(port_plan_request(request, c.entry_point).start, c.start);
  EXPECT_NEAR(*result.candidates[12].angle, 0.0, 1e-12);  // (0, 0, 100), straight down
}

TEST(PortSearch, RejectsByAngleLengthDistanceAndBoxWithKnownCounts) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.prune = true;
  // tan(25 deg) * 100 = 46.6 mm off the axis: the four corners (56.6 mm) go.
  request.max_angle = 25;
  auto r = search_ports(scene, request);
  EXPECT_EQ(r.rejected_angle, 4);
  EXPECT_EQ(count(r, PortOutcome::angle), 4);
  EXPECT_EQ(r.candidates[0].outcome, PortOutcome::angle);  // (-40, -40)
  // |goal - E| > 110 for those more than 45.8 mm off the axis: the corners again.
  request.max_angle = 90;
  request.max_length = 110;
  r = search_ports(scene, request);
  EXPECT_EQ(r.rejected_angle, 0);
  EXPECT_EQ(r.rejected_length, 4);
  // Under 105 mm: only 20 mm off the axis or less (101.98 mm), 9 kept of 25.
  request.max_length = 105;
  r = search_ports(scene, request);
  EXPECT_EQ(r.rejected_length, 16);
  // No room for the start: every candidate is within 200 mm.
  request.max_length = 300;
  request.start_depth = 200;
  r = search_ports(scene, request);
  EXPECT_EQ(r.rejected_too_close, 25);
  EXPECT_TRUE(r.top.empty());
  EXPECT_EQ(r.planned, 0);
  // A box whose top is z = 86: the start 15 mm in lies at z = 85 for the
  // axis, 85.57 at (20, 20), 86.07 at (40, 0), which is outside.
  request.start_depth = 15;
  request.plan.bounding_box.max.z() = 86;
  r = search_ports(scene, request);
  EXPECT_EQ(r.rejected_box, 16);
  EXPECT_EQ(r.planned + r.pruned, 9);
}

TEST(PortSearch, FindsThePortsOverTheGap) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.prune = false;
  const PortSearchResult r = search_ports(scene, request);
  EXPECT_EQ(r.status, PlanStatus::succeeded);
  EXPECT_EQ(r.planned, 25);
  ASSERT_EQ(r.top.size(), 3u);
  for (const RankedPort& port : r.top) {
    const PortCandidateResult& c = r.candidates[port.candidate];
    EXPECT_EQ(c.entry_point.x(), 0.0) << c.entry_point.transpose();  // over the gap
    EXPECT_EQ(*c.cost, 0.0);
    EXPECT_TRUE(c.feasible);
    EXPECT_EQ(port.plan.cost, 0.0);
  }
  // Candidate order breaks the tie between equal costs: (0,-40), (0,-20), (0,0).
  EXPECT_EQ(r.top[0].candidate, 10);
  EXPECT_EQ(r.top[1].candidate, 11);
  EXPECT_EQ(r.top[2].candidate, 12);
  // Everything off the gap goes through an organ.
  for (int i = 0; i < 25; ++i) {
    if (r.candidates[i].entry_point.x() != 0.0) {
      EXPECT_GT(*r.candidates[i].cost, 0.0) << i;
    }
  }
}

void expect_same_plan(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.control_points.size(), b.control_points.size());
  for (std::size_t k = 0; k < a.control_points.size(); ++k)
    EXPECT_EQ(a.control_points[k], b.control_points[k]);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.max_penetration_by_object, b.max_penetration_by_object);
}

TEST(PortSearch, PrunedEqualsExhaustiveAndEachPortIsAPlainPlan) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  // An asymmetric goal, so that costs differ, and a top the gap cannot fill.
  request.goal = Vec3(3, 10, 0);
  request.top = 7;
  request.prune = false;
  const PortSearchResult full = search_ports(scene, request);
  request.prune = true;
  const PortSearchResult pruned = search_ports(scene, request);
  EXPECT_EQ(full.pruned, 0);
  EXPECT_GT(pruned.pruned, 0);  // pruning happened
  EXPECT_EQ(pruned.planned + pruned.pruned, 25);
  ASSERT_EQ(pruned.top.size(), full.top.size());
  for (std::size_t k = 0; k < full.top.size(); ++k) {
    EXPECT_EQ(pruned.top[k].candidate, full.top[k].candidate) << k;
    expect_same_plan(pruned.top[k].plan, full.top[k].plan);
    // Bit for bit the plan of a plain request with that entry, start and seed.
    const PlanRequest alone =
        port_plan_request(request, full.candidates[full.top[k].candidate].entry_point);
    expect_same_plan(full.top[k].plan, plan(scene, alone));
  }
  // What the full search found for each pruned candidate ranks after the last port.
  const PortCandidateResult& last = full.candidates[full.top.back().candidate];
  for (std::size_t i = 0; i < pruned.candidates.size(); ++i) {
    if (pruned.candidates[i].outcome != PortOutcome::pruned) continue;
    const PortCandidateResult& c = full.candidates[i];
    EXPECT_TRUE((last.feasible && !c.feasible) || *c.objective > *last.objective) << i;
  }
  // And every lower bound is below its candidate's cost.
  for (const auto& c : full.candidates) EXPECT_LE(*c.lower_bound, *c.objective + 1e-9);
}

TEST(PortSearch, TheSameOnAnyNumberOfThreads) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.goal = Vec3(3, 10, 0);
  const PortSearchResult serial = search_ports(scene, request);
  const test::ThreadRunner threads(3);
  PortSearchControl control;
  control.runner = &threads;
  const PortSearchResult parallel = search_ports(scene, request, control);
  ASSERT_EQ(serial.candidates.size(), parallel.candidates.size());
  for (std::size_t i = 0; i < serial.candidates.size(); ++i) {
    EXPECT_EQ(serial.candidates[i].outcome, parallel.candidates[i].outcome) << i;
    EXPECT_EQ(serial.candidates[i].cost, parallel.candidates[i].cost) << i;
  }
  ASSERT_EQ(serial.top.size(), parallel.top.size());
  for (std::size_t k = 0; k < serial.top.size(); ++k)
    expect_same_plan(serial.top[k].plan, parallel.top[k].plan);
  EXPECT_EQ(serial.evaluations, parallel.evaluations);
}

TEST(PortSearch, EvaluationsAddUpOverEveryPlanRun) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.prune = false;
  request.top = 25;  // every candidate ranked, so every plan is in the answer
  long last_reported = -1;
  PortSearchControl control;
  control.progress = [&](const PortSearchProgress& p) { last_reported = p.evaluations; };
  const PortSearchResult r = search_ports(scene, request, control);
  ASSERT_EQ(r.top.size(), 25u);
  long sum = 0;
  for (const RankedPort& port : r.top) sum += port.plan.evaluations;
  EXPECT_GT(sum, 0);
  EXPECT_EQ(r.evaluations, sum);
  EXPECT_EQ(last_reported, sum);  // the last batch's report holds them all
}

TEST(PortSearch, ProgressAndCancelKeepTheFinishedPlans) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.prune = false;
  CancellationToken cancel;
  std::vector<PortSearchProgress> seen;
  PortSearchControl control;
  control.cancel = &cancel;
  control.progress = [&](const PortSearchProgress& p) {
    seen.push_back(p);
    if (p.done >= 8) cancel.cancel();  // after the first batch of 8 plans
  };
  const PortSearchResult r = search_ports(scene, request, control);
  EXPECT_EQ(r.status, PlanStatus::cancelled);
  ASSERT_EQ(seen.size(), 2u);  // before any plan, after the first batch
  EXPECT_EQ(seen[0].done, 0);
  EXPECT_EQ(seen[1].done, 8);
  EXPECT_EQ(seen[1].total, 25);
  EXPECT_EQ(r.planned, 8);
  EXPECT_EQ(r.cancelled, 17);
  ASSERT_EQ(r.top.size(), 3u);
  for (const RankedPort& port : r.top)
    EXPECT_EQ(r.candidates[port.candidate].outcome, PortOutcome::planned);
  EXPECT_EQ(*seen[1].best_cost, *r.candidates[r.top[0].candidate].objective);
  // No plan ran after the cancel: the first batch's evaluations are all.
  EXPECT_EQ(seen[0].evaluations, 0);
  EXPECT_GT(seen[1].evaluations, 0);
  EXPECT_EQ(r.evaluations, seen[1].evaluations);
}

TEST(PortSearch, BadSettingsAreRefused) {
  const Scene scene = gap_scene();
  PortSearchRequest request = wall_request();
  request.top = 0;
  EXPECT_THROW(search_ports(scene, request), std::invalid_argument);
  request = wall_request();
  request.max_angle = 181;
  EXPECT_THROW(search_ports(scene, request), std::invalid_argument);
  request = wall_request();
  request.plan.engine = "nope";
  EXPECT_THROW(search_ports(scene, request), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

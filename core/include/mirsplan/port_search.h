// Port placement: for a target, try every candidate trocar position, plan the
// path from each, and rank them (issue 14). A candidate E gives the plan
// entry_point = E, start = E + start_depth towards the goal; the plan's
// other fields are the request's, the same for every candidate, so the plan
// of a returned port is exactly plan() of that request.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <mirsplan/cancellation.h>
#include <mirsplan/geometry.h>
#include <mirsplan/planner.h>
#include <mirsplan/scene.h>
#include <mirsplan/task_runner.h>

namespace mirsplan {

struct PortCandidate {
  Vec3 entry_point = Vec3::Zero();
  std::optional<Vec3> normal;  // the surface's outward normal (unit); none: no angle test
};

struct PortSearchRequest {
  Vec3 goal = Vec3::Zero();
  std::vector<PortCandidate> candidates;
  double start_depth = 15.0;  // mm from E towards the goal
  double max_angle = 60.0;    // degrees between E -> goal and the inward normal
  double max_length = 300.0;  // mm, |goal - E|
  int top = 5;                // ports returned with their plans
  // Skip a candidate whose lower bound (its objective at the two end poses
  // alone) shows it cannot enter the top; never changes the top.
  bool prune = true;
  // Everything but entry_point and start (set per candidate); goal = goal.
  PlanRequest plan;
};

enum class PortOutcome {
  planned,
  pruned,     // its lower bound could not reach the top
  cancelled,  // the search was cancelled before its plan finished
  angle,      // rejected: E -> goal is steeper than max_angle to the inward normal
  length,     // rejected: |goal - E| > max_length
  too_close,  // rejected: |goal - E| <= start_depth, no room for the start
  box,        // rejected: the start lies outside the bounding box
};
const char* port_outcome_name(PortOutcome outcome);
bool is_rejection(PortOutcome outcome);

struct PortCandidateResult {
  Vec3 entry_point = Vec3::Zero();
  Vec3 start = Vec3::Zero();
  PortOutcome outcome = PortOutcome::planned;
  std::optional<double> angle;  // degrees, when the candidate has a normal
  double length = 0.0;          // |goal - E|
  // Not rejected: the objective at the start and goal poses, plus the length
  // term of the straight start -> goal; every path from this port costs more.
  std::optional<double> lower_bound;
  // Planned: the plan's G, its objective J (= G without optional terms) and
  // its feasibility.
  std::optional<double> cost, objective;
  bool feasible = false;
};

struct RankedPort {
  int candidate = 0;  // index into PortSearchResult::candidates
  PlanResult plan;
};

struct PortSearchResult {
  PlanStatus status = PlanStatus::succeeded;
  std::vector<PortCandidateResult> candidates;  // in request order
  // Feasible first, then by objective, then by candidate index.
  std::vector<RankedPort> top;
  int planned = 0, pruned = 0, cancelled = 0;
  int rejected_angle = 0, rejected_length = 0, rejected_too_close = 0, rejected_box = 0;
  long evaluations = 0;  // cost evaluations G of every plan run, cancelled ones too
  double elapsed_ms = 0.0;
};

struct PortSearchProgress {
  int done = 0;                     // candidates settled: planned, pruned or rejected
  int total = 0;                    // all candidates
  std::optional<double> best_cost;  // the objective of the best port so far
  bool best_feasible = false;
  long evaluations = 0;  // cost evaluations G of the plans run so far
  double elapsed_ms = 0.0;
};

struct PortSearchControl {
  // Called on the calling thread after each batch of plans.
  std::function<void(const PortSearchProgress&)> progress;
  const CancellationToken* cancel = nullptr;
  // Plans of one batch run on it in parallel; none = one after another.
  const TaskRunner* runner = nullptr;
};

// Throws std::invalid_argument as plan() does for the plan's fields, and for
// top < 1, start_depth < 0, max_angle outside [0, 180] or max_length <= 0.
PortSearchResult search_ports(const Scene& scene, const PortSearchRequest& request,
                              const PortSearchControl& control = {});

// The plan request of one candidate: request.plan with its entry and start.
PlanRequest port_plan_request(const PortSearchRequest& request, const Vec3& entry_point);

}  // namespace mirsplan

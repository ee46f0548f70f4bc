// The planner: scene + plan request -> result (docs/model.md, items 5-9),
// and the evaluation of a given trajectory without optimisation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mirsplan/cancellation.h>
#include <mirsplan/cost.h>
#include <mirsplan/geometry.h>
#include <mirsplan/objective.h>
#include <mirsplan/optimizer.h>
#include <mirsplan/probe.h>
#include <mirsplan/run_control.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct PlanRequest {
  Vec3 entry_point = Vec3::Zero();
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  int degree = 5;
  int steps = 100;
  Box bounding_box;  // the api fills the default (scene bounds + margin)
  ProbeSpec probe;
  OptimizerOptions optimizer;
  // A warm start: all degree+1 control points of the first curve, e.g. a
  // previous plan's; the first and last must equal start and goal exactly,
  // interior ones outside the box are clamped into it. Empty: the first
  // curve is optimizer.initial. The planner passes the straight line and the
  // other fixed curves as further starts either way; the default optimiser
  // uses them only for a cold plan.
  std::vector<Vec3> initial_control_points;
  std::string engine = kDefaultEngine;
  ObjectiveTerms terms;  // optional terms beyond G; none by default
};

enum class PlanStatus { succeeded, cancelled };

struct PlanResult {
  PlanStatus status = PlanStatus::succeeded;
  bool timed_out = false;
  std::vector<Vec3> control_points;  // all degree+1
  double initial_cost = 0.0;         // G(x0)
  double cost = 0.0;                 // G of the result
  double cost_per_step = 0.0;        // G/S
  // The minimised objective J when request.terms adds to G (else J = G).
  ObjectiveTerms terms;
  double initial_objective = 0.0;
  double objective = 0.0;
  double path_length = 0.0;  // mm, along the samples
  long evaluations = 0;
  int restarts = 0;
  double elapsed_ms = 0.0;
  bool feasible = true;
  std::vector<double> max_penetration_by_object;  // unweighted mm, per scene object
  std::vector<TraceSample> trace;
  std::vector<ConvergencePoint> convergence;  // thinned to kMaxConvergencePoints
};

constexpr std::size_t kMaxConvergencePoints = 256;
constexpr double kDefaultBoxMargin = 10.0;  // mm around the scene when no box is given

struct EvaluateRequest {
  Vec3 entry_point = Vec3::Zero();
  ProbeSpec probe;
  std::string engine = kDefaultEngine;
  std::vector<Vec3> control_points;  // all degree+1, sampled at `steps`
  int steps = 100;
  std::vector<Vec3> tips;  // or explicit tip positions
  bool use_tips = false;
  bool trace = true;  // false: only the totals, no per-pose samples are kept
};

struct EvaluateResult {
  double cost = 0.0;
  double cost_per_step = 0.0;
  bool feasible = true;
  std::vector<double> max_penetration_by_object;
  std::vector<TraceSample> trace;
};

// Throws std::invalid_argument for an unknown engine or method, an engine
// that does not support the probe shape, or initial_control_points of the
// wrong count or ends (the api validates these first).
PlanResult plan(const Scene& scene, const PlanRequest& request, const RunControl& control = {});
EvaluateResult evaluate(const Scene& scene, const EvaluateRequest& request);

// Feasibility (item 9): no object's largest PD exceeds its max_penetration.
bool is_feasible(const Scene& scene, const std::vector<double>& max_penetration_by_object);

}  // namespace mirsplan

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <mirsplan/bezier.h>
#include <mirsplan/planner.h>
#include <mirsplan/random.h>

#include "planner/engine_for.h"

namespace mirsplan {

std::unique_ptr<PenetrationEngine> engine_for(const std::string& name, ProbeShape shape) {
  auto engine = make_engine(name);
  if (!engine) throw std::invalid_argument("unknown engine '" + name + "'");
  if (!engine->supports(shape))
    throw std::invalid_argument("engine '" + name + "' does not support the " +
                                probe_shape_name(shape) + " probe");
  return engine;
}

namespace {

// The interior control points P_1..P_{d-1} are the 3(d-1) variables (item 5).
std::vector<double> as_variables(const std::vector<Vec3>& interior) {
  std::vector<double> x;
  for (const Vec3& p : interior)
    for (int k = 0; k < 3; ++k) x.push_back(p[k]);
  return x;
}

// Control point P_i of the straight line, as a degree-d curve: start + i/d (goal - start).
Vec3 straight_point(const PlanRequest& r, int i) {
  return r.start + (static_cast<double>(i) / r.degree) * (r.goal - r.start);
}

// Starts worth trying besides x0: the straight line, and the curve that
// waits near the entry point (a short probe crosses little tissue) before it
// goes to the goal.
std::vector<std::vector<double>> seeds(const PlanRequest& r) {
  std::vector<Vec3> straight, waiting;
  for (int i = 1; i < r.degree; ++i) {
    straight.push_back(straight_point(r, i));
    waiting.push_back(r.entry_point);
  }
  return {as_variables(straight), as_variables(waiting)};
}

constexpr int kMinCoarseSteps = 10;  // samples of the exploring objective, at least

std::vector<double> initial_point(const PlanRequest& r) {
  if (!r.initial_control_points.empty())  // a warm start: its interior points
    return as_variables({r.initial_control_points.begin() + 1, r.initial_control_points.end() - 1});
  std::vector<double> x(3 * (r.degree - 1));
  Random random(r.optimizer.seed);
  for (int i = 1; i < r.degree; ++i) {
    const Vec3 straight = straight_point(r, i);
    for (int k = 0; k < 3; ++k) {
      double& value = x[3 * (i - 1) + k];
      value = r.optimizer.initial == InitialTrajectory::straight
                  ? straight[k]
                  : random.uniform(r.bounding_box.min[k], r.bounding_box.max[k]);
    }
  }
  return x;
}

std::vector<ConvergencePoint> thinned(const std::vector<ConvergencePoint>& history) {
  if (history.size() <= kMaxConvergencePoints) return history;
  std::vector<ConvergencePoint> out;
  const double stride = static_cast<double>(history.size() - 1) / (kMaxConvergencePoints - 1);
  for (std::size_t k = 0; k < kMaxConvergencePoints; ++k)
    out.push_back(history[static_cast<std::size_t>(k * stride + 0.5)]);
  out.back() = history.back();
  return out;
}

// Trace, per-object maxima and feasibility of a list of tips; without a
// `trace` only the totals are kept (one buffer of depths, no samples).
void fill_trace(const CostFunction& cost, const std::vector<Vec3>& tips,
                const std::vector<double>* u, std::vector<TraceSample>* trace,
                std::vector<double>* max_by_object, double* total) {
  const std::size_t objects = cost.scene().objects().size();
  max_by_object->assign(objects, 0.0);
  if (trace) {
    trace->clear();
    trace->reserve(tips.size());
  }
  *total = 0.0;
  std::vector<double> depths(objects, 0.0);
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const double pd = cost.pose_cost(tips[i], depths.data());
    for (std::size_t o = 0; o < objects; ++o)
      (*max_by_object)[o] = std::max((*max_by_object)[o], depths[o]);
    *total += pd;
    if (!trace) continue;
    TraceSample s;
    if (u) s.u = (*u)[i];
    s.tip = tips[i];
    s.pd = pd;
    s.pd_by_object = depths;
    trace->push_back(std::move(s));
  }
}

}  // namespace

bool is_feasible(const Scene& scene, const std::vector<double>& max_penetration_by_object) {
  const auto& objects = scene.objects();
  for (std::size_t o = 0; o < objects.size(); ++o)
    if (objects[o].max_penetration && max_penetration_by_object[o] > *objects[o].max_penetration)
      return false;
  return true;
}

PlanResult plan(const Scene& scene, const PlanRequest& request, const RunControl& control) {
  const auto start_time = std::chrono::steady_clock::now();
  const auto engine = engine_for(request.engine, request.probe.shape);
  const auto optimizer = make_optimizer(request.optimizer.method);
  if (!optimizer)
    throw std::invalid_argument("unknown optimizer method '" + request.optimizer.method + "'");
  if (request.degree < kMinDegree || request.degree > kMaxDegree || request.steps < 2)
    throw std::invalid_argument("degree or steps out of range");
  const std::vector<Vec3>& warm = request.initial_control_points;
  if (!warm.empty() && (warm.size() != static_cast<std::size_t>(request.degree) + 1 ||
                        warm.front() != request.start || warm.back() != request.goal))
    throw std::invalid_argument("initial_control_points needs degree+1 points from start to goal");

  const CostFunction cost(scene, request.probe, request.entry_point, *engine);
  const BezierSampler sampler(request.degree, request.steps);
  const TrajectoryObjective objective(cost, sampler, request.start, request.goal, request.terms);

  OptimizationProblem problem;
  problem.dimension = objective.dimension();
  for (int i = 1; i < request.degree; ++i)
    for (int k = 0; k < 3; ++k) {
      problem.lower.push_back(request.bounding_box.min[k]);
      problem.upper.push_back(request.bounding_box.max[k]);
    }
  // Every start inside the box: a warm start's or a fixed curve's points may lie outside.
  problem.x0 = initial_point(request);
  problem.clamp_into_box(problem.x0);
  problem.seeds = seeds(request);
  for (std::vector<double>& seed : problem.seeds) problem.clamp_into_box(seed);
  problem.objective = [&](const double* x) { return objective(x, nullptr); };
  problem.objective_with_gradient = [&](const double* x, double* gradient) {
    return objective(x, gradient);
  };
  // Exploring on a quarter of the samples costs a quarter and finds the same basins.
  const int coarse_steps = std::min(request.steps, std::max(kMinCoarseSteps, request.steps / 4));
  const BezierSampler coarse_sampler(request.degree, coarse_steps);
  const TrajectoryObjective coarse(cost, coarse_sampler, request.start, request.goal,
                                   request.terms);
  problem.coarse_objective_with_gradient = [&](const double* x, double* gradient) {
    return coarse(x, gradient);
  };
  OptimizerOptions options = request.optimizer;
  options.warm_start = !warm.empty();
  const OptimizerResult best = optimizer->minimize(problem, options, control);

  PlanResult result;
  result.status = best.cancelled ? PlanStatus::cancelled : PlanStatus::succeeded;
  result.timed_out = best.timed_out;
  result.control_points = objective.control_points(best.x.data());
  result.terms = request.terms;
  result.initial_objective = best.initial_cost;
  result.objective = best.cost;
  result.evaluations = best.evaluations;
  result.restarts = best.restarts;
  std::vector<Vec3> tips;
  sampler.sample(result.control_points, &tips);
  std::vector<double> u(request.steps);
  for (int i = 0; i < request.steps; ++i) u[i] = sampler.u(i);
  fill_trace(cost, tips, &u, &result.trace, &result.max_penetration_by_object, &result.cost);
  result.path_length = path_length(tips);
  if (request.terms.any()) {
    // The record is G itself; J is reported beside it.
    result.initial_cost = objective.cost(problem.x0.data());
  } else {
    result.initial_cost = best.initial_cost;
    result.cost = best.cost;  // identical to the trace's sum; the optimiser's value is the record
  }
  result.cost_per_step = result.cost / request.steps;
  result.feasible = is_feasible(scene, result.max_penetration_by_object);
  result.convergence = thinned(best.convergence);
  result.elapsed_ms = elapsed_ms_since(start_time);
  return result;
}

EvaluateResult evaluate(const Scene& scene, const EvaluateRequest& request) {
  const auto engine = engine_for(request.engine, request.probe.shape);
  const CostFunction cost(scene, request.probe, request.entry_point, *engine);
  EvaluateResult result;
  std::vector<Vec3> tips = request.tips;
  std::vector<double> u;
  if (!request.use_tips) {
    if (request.control_points.size() < 2 || request.steps < 2)
      throw std::invalid_argument("control_points needs at least 2 points and steps at least 2");
    const BezierSampler sampler(static_cast<int>(request.control_points.size()) - 1, request.steps);
    sampler.sample(request.control_points, &tips);
    for (int i = 0; i < request.steps; ++i) u.push_back(sampler.u(i));
  }
  fill_trace(cost, tips, request.use_tips ? nullptr : &u, request.trace ? &result.trace : nullptr,
             &result.max_penetration_by_object, &result.cost);
  result.cost_per_step = tips.empty() ? 0.0 : result.cost / tips.size();
  result.feasible = is_feasible(scene, result.max_penetration_by_object);
  return result;
}

}  // namespace mirsplan

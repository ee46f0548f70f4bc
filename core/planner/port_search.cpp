#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <mirsplan/port_search.h>

#include "planner/engine_for.h"

namespace mirsplan {

namespace {

// Plans are run in batches of this many, in the order of their lower bounds,
// and the pruning decides only between batches: the same request then prunes
// the same candidates on any number of threads.
constexpr int kBatch = 8;
// A lower bound is the sum of two of the objective's terms; the objective
// adds the rest in another order, so allow for rounding before pruning.
constexpr double kRelativeSlack = 1e-9;

double milliseconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// What the two end poses alone say about a candidate's plan: a lower bound on
// its objective, and whether some object is already past its limit there.
struct EndPoses {
  double lower_bound = 0.0;
  bool infeasible = false;
};

EndPoses end_poses(const Scene& scene, const PlanRequest& r, const PenetrationEngine& engine) {
  const CostFunction cost(scene, r.probe, r.entry_point, engine);
  EndPoses out;
  std::vector<double> by_object(scene.objects().size());
  for (const Vec3& tip : {r.start, r.goal}) {
    out.lower_bound += cost.pose_cost(tip, by_object.data());
    if (r.terms.safety_margin > 0.0)
      out.lower_bound += cost.pose_terms(tip, r.terms.safety_margin).margin;
    for (std::size_t o = 0; o < by_object.size(); ++o) {
      const auto& limit = scene.objects()[o].max_penetration;
      if (limit && by_object[o] > *limit * (1 + kRelativeSlack) + 1e-12) out.infeasible = true;
    }
  }
  // The tip path is at least the straight distance.
  out.lower_bound += r.terms.length_weight * (r.goal - r.start).norm();
  return out;
}

// Feasible first, then the lower objective, then the earlier candidate.
bool ranks_before(const PortCandidateResult& a, int ia, const PortCandidateResult& b, int ib) {
  if (a.feasible != b.feasible) return a.feasible;
  if (*a.objective != *b.objective) return *a.objective < *b.objective;
  return ia < ib;
}

}  // namespace

const char* port_outcome_name(PortOutcome outcome) {
  switch (outcome) {
    case PortOutcome::planned:
      return "planned";
    case PortOutcome::pruned:
      return "pruned";
    case PortOutcome::cancelled:
      return "cancelled";
    case PortOutcome::angle:
      return "angle";
    case PortOutcome::length:
      return "length";
    case PortOutcome::too_close:
      return "too_close";
    case PortOutcome::box:
      return "box";
  }
  return "planned";
}

bool is_rejection(PortOutcome outcome) {
  return outcome == PortOutcome::angle || outcome == PortOutcome::length ||
         outcome == PortOutcome::too_close || outcome == PortOutcome::box;
}

PlanRequest port_plan_request(const PortSearchRequest& request, const Vec3& entry_point) {
  PlanRequest r = request.plan;
  r.entry_point = entry_point;
  r.goal = request.goal;
  const Vec3 towards = request.goal - entry_point;
  const double length = towards.norm();
  r.start =
      length > 0.0 ? Vec3(entry_point + (request.start_depth / length) * towards) : entry_point;
  r.initial_control_points.clear();  // each port starts from its own start
  return r;
}

PortSearchResult search_ports(const Scene& scene, const PortSearchRequest& request,
                              const PortSearchControl& control) {
  const auto started = std::chrono::steady_clock::now();
  if (request.top < 1) throw std::invalid_argument("top must be at least 1");
  if (!(request.start_depth >= 0.0)) throw std::invalid_argument("start_depth must be >= 0");
  if (!(request.max_angle >= 0.0 && request.max_angle <= 180.0))
    throw std::invalid_argument("max_angle must be within [0, 180] degrees");
  if (!(request.max_length > 0.0)) throw std::invalid_argument("max_length must be > 0");
  const auto engine = engine_for(request.plan.engine, request.plan.probe.shape);

  PortSearchResult result;
  const int total = static_cast<int>(request.candidates.size());
  result.candidates.resize(total);
  std::vector<PlanRequest> plans(total);
  std::vector<EndPoses> ends(total);
  std::vector<int> viable;
  // The geometric rules first: each candidate is rejected for the first rule
  // it breaks, in the order angle, length, too close, box.
  for (int i = 0; i < total; ++i) {
    const PortCandidate& c = request.candidates[i];
    PortCandidateResult& out = result.candidates[i];
    out.entry_point = c.entry_point;
    plans[i] = port_plan_request(request, c.entry_point);
    out.start = plans[i].start;
    const Vec3 towards = request.goal - c.entry_point;
    out.length = towards.norm();
    if (c.normal && out.length > 0.0) {
      const double cosine = std::clamp(-c.normal->dot(towards) / out.length, -1.0, 1.0);
      out.angle = std::acos(cosine) * 180.0 / M_PI;
    }
    if (out.angle && *out.angle > request.max_angle) {
      out.outcome = PortOutcome::angle;
    } else if (out.length > request.max_length) {
      out.outcome = PortOutcome::length;
    } else if (out.length <= request.start_depth) {
      out.outcome = PortOutcome::too_close;
    } else if (!request.plan.bounding_box.contains(out.start)) {
      out.outcome = PortOutcome::box;
    } else {
      ends[i] = end_poses(scene, plans[i], *engine);
      out.lower_bound = ends[i].lower_bound;
      viable.push_back(i);
    }
  }
  for (const auto& c : result.candidates) {
    result.rejected_angle += c.outcome == PortOutcome::angle;
    result.rejected_length += c.outcome == PortOutcome::length;
    result.rejected_too_close += c.outcome == PortOutcome::too_close;
    result.rejected_box += c.outcome == PortOutcome::box;
  }
  std::stable_sort(viable.begin(), viable.end(),
                   [&](int a, int b) { return ends[a].lower_bound < ends[b].lower_bound; });

  int settled = total - static_cast<int>(viable.size());
  std::vector<int> ranked;  // planned candidates, best first, at most `top`
  std::vector<PlanResult> ranked_plans;
  const auto report = [&] {
    if (!control.progress) return;
    PortSearchProgress p;
    p.done = settled;
    p.total = total;
    if (!ranked.empty()) {
      p.best_cost = result.candidates[ranked.front()].objective;
      p.best_feasible = result.candidates[ranked.front()].feasible;
    }
    p.evaluations = result.evaluations;
    p.elapsed_ms = milliseconds_since(started);
    control.progress(p);
  };
  report();
  // A candidate cannot enter a full top when the last one there is ranked
  // before anything the candidate can still reach.
  const auto cannot_enter = [&](int i) {
    if (!request.prune || static_cast<int>(ranked.size()) < request.top) return false;
    const PortCandidateResult& last = result.candidates[ranked.back()];
    const double bound = *last.objective * (1 + kRelativeSlack) + 1e-12;
    if (last.feasible) return ends[i].infeasible || ends[i].lower_bound > bound;
    return ends[i].infeasible && ends[i].lower_bound > bound;
  };

  const SerialRunner serial;
  const TaskRunner& runner = control.runner ? *control.runner : serial;
  bool cancelled = false;
  for (std::size_t next = 0; next < viable.size();) {
    if (control.cancel && control.cancel->cancelled()) cancelled = true;
    std::vector<int> batch;
    for (; next < viable.size() && static_cast<int>(batch.size()) < kBatch; ++next) {
      const int i = viable[next];
      if (cancelled) {
        result.candidates[i].outcome = PortOutcome::cancelled;  // not reached: not settled
        continue;
      } else if (cannot_enter(i)) {
        result.candidates[i].outcome = PortOutcome::pruned;
      } else {
        batch.push_back(i);
        continue;
      }
      ++settled;
    }
    if (batch.empty()) continue;
    std::vector<PlanResult> done(batch.size());
    runner.run(static_cast<int>(batch.size()), [&](int k) {
      RunControl own;
      own.cancel = control.cancel;
      done[k] = plan(scene, plans[batch[k]], own);
    });
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const int i = batch[k];
      result.evaluations += done[k].evaluations;
      PortCandidateResult& out = result.candidates[i];
      if (done[k].status == PlanStatus::cancelled) {
        out.outcome = PortOutcome::cancelled;  // its best so far is not its plan
        cancelled = true;
        continue;
      }
      ++settled;
      out.outcome = PortOutcome::planned;
      out.cost = done[k].cost;
      out.objective = done[k].objective;
      out.feasible = done[k].feasible;
      // Into the ranking, which keeps the best `top`.
      std::size_t at = 0;
      while (at < ranked.size() && ranks_before(result.candidates[ranked[at]], ranked[at], out, i))
        ++at;
      if (static_cast<int>(at) >= request.top) continue;
      ranked.insert(ranked.begin() + static_cast<long>(at), i);
      ranked_plans.insert(ranked_plans.begin() + static_cast<long>(at), std::move(done[k]));
      if (static_cast<int>(ranked.size()) > request.top) {
        ranked.pop_back();
        ranked_plans.pop_back();
      }
    }
    report();
  }
  for (const auto& c : result.candidates) {
    result.planned += c.outcome == PortOutcome::planned;
    result.pruned += c.outcome == PortOutcome::pruned;
    result.cancelled += c.outcome == PortOutcome::cancelled;
  }
  result.status = cancelled ? PlanStatus::cancelled : PlanStatus::succeeded;
  for (std::size_t k = 0; k < ranked.size(); ++k)
    result.top.push_back({ranked[k], std::move(ranked_plans[k])});
  result.elapsed_ms = milliseconds_since(started);
  return result;
}

}  // namespace mirsplan

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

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

namespace {

void check_request(const PortSearchRequest& request) {
  if (request.top < 1) throw std::invalid_argument("top must be at least 1");
  if (!(request.start_depth >= 0.0)) throw std::invalid_argument("start_depth must be >= 0");
  if (!(request.max_angle >= 0.0 && request.max_angle <= 180.0))
    throw std::invalid_argument("max_angle must be within [0, 180] degrees");
  if (!(request.max_length > 0.0)) throw std::invalid_argument("max_length must be > 0");
}

// The candidates that pass the geometric rules: each candidate's plan
// request and end poses, and the viable ones in the order of their lower
// bounds (the most promising planned first, so the top fills early).
struct Screened {
  std::vector<PlanRequest> plans;
  std::vector<EndPoses> ends;
  std::vector<int> viable;
};

// The candidate's entry point, start, length and (with a normal) the angle
// between E -> goal and the inward normal.
void describe_candidate(const PortSearchRequest& request, const PortCandidate& c,
                        const PlanRequest& plan, PortCandidateResult& out) {
  out.entry_point = c.entry_point;
  out.start = plan.start;
  const Vec3 towards = request.goal - c.entry_point;
  out.length = towards.norm();
  if (c.normal && out.length > 0.0) {
    const double cosine = std::clamp(-c.normal->dot(towards) / out.length, -1.0, 1.0);
    out.angle = std::acos(cosine) * 180.0 / M_PI;
  }
}

// The first geometric rule a described candidate breaks, in the order angle,
// length, too close, box; none when it is to be planned.
std::optional<PortOutcome> broken_rule(const PortSearchRequest& request,
                                       const PortCandidateResult& out) {
  if (out.angle && *out.angle > request.max_angle) return PortOutcome::angle;
  if (out.length > request.max_length) return PortOutcome::length;
  if (out.length <= request.start_depth) return PortOutcome::too_close;
  if (!request.plan.bounding_box.contains(out.start)) return PortOutcome::box;
  return std::nullopt;
}

Screened screen_candidates(const Scene& scene, const PortSearchRequest& request,
                           const PenetrationEngine& engine, PortSearchResult& result) {
  const int total = static_cast<int>(request.candidates.size());
  result.candidates.resize(total);
  Screened s{std::vector<PlanRequest>(total), std::vector<EndPoses>(total), {}};
  for (int i = 0; i < total; ++i) {
    PortCandidateResult& out = result.candidates[i];
    s.plans[i] = port_plan_request(request, request.candidates[i].entry_point);
    describe_candidate(request, request.candidates[i], s.plans[i], out);
    if (const auto rule = broken_rule(request, out)) {
      out.outcome = *rule;
    } else {
      s.ends[i] = end_poses(scene, s.plans[i], engine);
      out.lower_bound = s.ends[i].lower_bound;
      s.viable.push_back(i);
    }
  }
  std::stable_sort(s.viable.begin(), s.viable.end(),
                   [&](int a, int b) { return s.ends[a].lower_bound < s.ends[b].lower_bound; });
  return s;
}

void count_rejections(PortSearchResult& result) {
  for (const auto& c : result.candidates) {
    result.rejected_angle += c.outcome == PortOutcome::angle;
    result.rejected_length += c.outcome == PortOutcome::length;
    result.rejected_too_close += c.outcome == PortOutcome::too_close;
    result.rejected_box += c.outcome == PortOutcome::box;
  }
}

void count_outcomes(PortSearchResult& result) {
  for (const auto& c : result.candidates) {
    result.planned += c.outcome == PortOutcome::planned;
    result.pruned += c.outcome == PortOutcome::pruned;
    result.cancelled += c.outcome == PortOutcome::cancelled;
  }
}

// The viable candidates' plans, in batches of kBatch in the order of their
// lower bounds, keeping the best `top`; between batches a candidate that
// cannot enter the full top is pruned, and after a cancel the rest are
// cancelled. The result's candidates get their outcomes and costs.
class BatchedPlans {
 public:
  BatchedPlans(const Scene& scene, const PortSearchRequest& request,
               const PortSearchControl& control, const Screened& screened,
               std::chrono::steady_clock::time_point started, PortSearchResult& result)
      : scene_(scene),
        request_(request),
        control_(control),
        screened_(screened),
        started_(started),
        result_(result),
        settled_(static_cast<int>(result.candidates.size() - screened.viable.size())) {}

  // Returns whether the search was cancelled.
  bool run() {
    const SerialRunner serial;
    const TaskRunner& runner = control_.runner ? *control_.runner : serial;
    report();
    for (std::size_t next = 0; next < screened_.viable.size();) {
      if (control_.cancel && control_.cancel->cancelled()) cancelled_ = true;
      const std::vector<int> batch = next_batch(next);
      if (batch.empty()) continue;
      std::vector<PlanResult> done(batch.size());
      runner.run(static_cast<int>(batch.size()), [&](int k) {
        RunControl own;
        own.cancel = control_.cancel;
        done[k] = plan(scene_, screened_.plans[batch[k]], own);
      });
      for (std::size_t k = 0; k < batch.size(); ++k) record(batch[k], std::move(done[k]));
      report();
    }
    return cancelled_;
  }

  // The ports ranked best first, with their plans.
  std::vector<RankedPort> top() {
    std::vector<RankedPort> out;
    for (std::size_t k = 0; k < ranked_.size(); ++k)
      out.push_back({ranked_[k], std::move(ranked_plans_[k])});
    return out;
  }

 private:
  void report() const {
    if (!control_.progress) return;
    PortSearchProgress p;
    p.done = settled_;
    p.total = static_cast<int>(result_.candidates.size());
    if (!ranked_.empty()) {
      p.best_cost = result_.candidates[ranked_.front()].objective;
      p.best_feasible = result_.candidates[ranked_.front()].feasible;
    }
    p.evaluations = result_.evaluations;
    p.elapsed_ms = milliseconds_since(started_);
    control_.progress(p);
  }

  // A candidate cannot enter a full top when the last one there is ranked
  // before anything the candidate can still reach.
  bool cannot_enter(int i) const {
    if (!request_.prune || static_cast<int>(ranked_.size()) < request_.top) return false;
    const PortCandidateResult& last = result_.candidates[ranked_.back()];
    const double bound = *last.objective * (1 + kRelativeSlack) + 1e-12;
    const EndPoses& ends = screened_.ends[i];
    if (last.feasible) return ends.infeasible || ends.lower_bound > bound;
    return ends.infeasible && ends.lower_bound > bound;
  }

  // The next (at most kBatch) candidates to plan from viable[next...]; the
  // pruned and cancelled ones on the way are marked and passed over.
  std::vector<int> next_batch(std::size_t& next) {
    std::vector<int> batch;
    for (; next < screened_.viable.size() && static_cast<int>(batch.size()) < kBatch; ++next) {
      const int i = screened_.viable[next];
      if (cancelled_) {
        result_.candidates[i].outcome = PortOutcome::cancelled;  // not reached: not settled
      } else if (cannot_enter(i)) {
        result_.candidates[i].outcome = PortOutcome::pruned;
        ++settled_;
      } else {
        batch.push_back(i);
      }
    }
    return batch;
  }

  void record(int i, PlanResult&& done) {
    result_.evaluations += done.evaluations;
    PortCandidateResult& out = result_.candidates[i];
    if (done.status == PlanStatus::cancelled) {
      out.outcome = PortOutcome::cancelled;  // its best so far is not its plan
      cancelled_ = true;
      return;
    }
    ++settled_;
    out.outcome = PortOutcome::planned;
    out.cost = done.cost;
    out.objective = done.objective;
    out.feasible = done.feasible;
    rank(i, std::move(done));
  }

  // Into the ranking, which keeps the best `top`.
  void rank(int i, PlanResult&& done) {
    const PortCandidateResult& out = result_.candidates[i];
    std::size_t at = 0;
    while (at < ranked_.size() &&
           ranks_before(result_.candidates[ranked_[at]], ranked_[at], out, i))
      ++at;
    if (static_cast<int>(at) >= request_.top) return;
    ranked_.insert(ranked_.begin() + static_cast<long>(at), i);
    ranked_plans_.insert(ranked_plans_.begin() + static_cast<long>(at), std::move(done));
    if (static_cast<int>(ranked_.size()) > request_.top) {
      ranked_.pop_back();
      ranked_plans_.pop_back();
    }
  }

  const Scene& scene_;
  const PortSearchRequest& request_;
  const PortSearchControl& control_;
  const Screened& screened_;
  const std::chrono::steady_clock::time_point started_;
  PortSearchResult& result_;
  int settled_;  // candidates rejected, pruned or planned
  bool cancelled_ = false;
  std::vector<int> ranked_;  // planned candidates, best first, at most `top`
  std::vector<PlanResult> ranked_plans_;
};

}  // namespace

PortSearchResult search_ports(const Scene& scene, const PortSearchRequest& request,
                              const PortSearchControl& control) {
  const auto started = std::chrono::steady_clock::now();
  check_request(request);
  const auto engine = engine_for(request.plan.engine, request.plan.probe.shape);

  PortSearchResult result;
  const Screened screened = screen_candidates(scene, request, *engine, result);
  count_rejections(result);
  BatchedPlans plans(scene, request, control, screened, started, result);
  const bool cancelled = plans.run();
  count_outcomes(result);
  result.status = cancelled ? PlanStatus::cancelled : PlanStatus::succeeded;
  result.top = plans.top();
  result.elapsed_ms = milliseconds_since(started);
  return result;
}

}  // namespace mirsplan

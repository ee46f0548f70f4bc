#include "optimizers/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mirsplan {
namespace {

// Standard coefficients: reflection, expansion, contraction, shrink.
constexpr double kReflect = 1.0, kExpand = 2.0, kContract = 0.5, kShrink = 0.5;

struct Vertex {
  std::vector<double> x;
  double f;
};

class Search {
 public:
  Search(const OptimizationProblem& p, EvaluationTracker& f) : p_(p), f_(f), n_(p.dimension) {}

  // x0 + λ_j e_j (paper eq. 9), stepping inwards where +λ_j would leave the box.
  void build_simplex(const std::vector<double>& x0, double f0) {
    simplex_.assign(1, Vertex{x0, f0});
    for (int j = 0; j < n_ && !f_.should_stop(); ++j) {
      const double lambda = NelderMead::kStepFraction * (p_.upper[j] - p_.lower[j]);
      Vertex v{x0, 0.0};
      v.x[j] += (x0[j] + lambda <= p_.upper[j]) ? lambda : -lambda;
      p_.clamp_into_box(v.x);
      v.f = f_(v.x.data());
      simplex_.push_back(std::move(v));
    }
  }

  // Largest distance (max norm) of a vertex from the best one.
  double size() const {
    double s = 0.0;
    for (const Vertex& v : simplex_)
      for (int j = 0; j < n_; ++j) s = std::max(s, std::abs(v.x[j] - simplex_[0].x[j]));
    return s;
  }

  void sort() {
    std::stable_sort(simplex_.begin(), simplex_.end(),
                     [](const Vertex& a, const Vertex& b) { return a.f < b.f; });
  }

  Vertex trial(const std::vector<double>& centroid, const std::vector<double>& towards, double t) {
    Vertex v{centroid, 0.0};
    for (int j = 0; j < n_; ++j) v.x[j] = centroid[j] + t * (towards[j] - centroid[j]);
    p_.clamp_into_box(v.x);
    v.f = f_(v.x.data());
    return v;
  }

  // One Nelder–Mead iteration on a sorted simplex.
  void step() {
    Vertex& worst = simplex_.back();
    std::vector<double> centroid(n_, 0.0);
    for (std::size_t i = 0; i + 1 < simplex_.size(); ++i)
      for (int j = 0; j < n_; ++j) centroid[j] += simplex_[i].x[j];
    for (double& c : centroid) c /= n_;

    Vertex reflected = trial(centroid, worst.x, -kReflect);
    if (reflected.f < simplex_[0].f) {
      Vertex expanded = trial(centroid, worst.x, -kExpand);
      worst = expanded.f < reflected.f ? std::move(expanded) : std::move(reflected);
      return;
    }
    if (reflected.f < simplex_[simplex_.size() - 2].f) {
      worst = std::move(reflected);
      return;
    }
    const bool outside = reflected.f < worst.f;
    Vertex contracted =
        outside ? trial(centroid, reflected.x, kContract) : trial(centroid, worst.x, kContract);
    if (contracted.f < std::min(reflected.f, worst.f)) {
      worst = std::move(contracted);
      return;
    }
    for (std::size_t i = 1; i < simplex_.size() && !f_.should_stop(); ++i) {
      for (int j = 0; j < n_; ++j)
        simplex_[i].x[j] = simplex_[0].x[j] + kShrink * (simplex_[i].x[j] - simplex_[0].x[j]);
      simplex_[i].f = f_(simplex_[i].x.data());
    }
  }

  const Vertex& best() const { return simplex_[0]; }

 private:
  const OptimizationProblem& p_;
  EvaluationTracker& f_;
  int n_;
  std::vector<Vertex> simplex_;
};

}  // namespace

OptimizerResult NelderMead::minimize(const OptimizationProblem& problem,
                                     const OptimizerOptions& options,
                                     const RunControl& control) const {
  EvaluationTracker tracker(problem, options, control);
  Search search(problem, tracker);
  std::vector<double> x0 = problem.x0;
  problem.clamp_into_box(x0);
  const double f0 = tracker(x0.data());
  if (problem.dimension == 0) return tracker.result();
  search.build_simplex(x0, f0);
  double best_at_restart = f0;
  int restarts = 0;
  while (!tracker.should_stop()) {
    search.sort();
    if (search.size() > options.tolerance) {
      search.step();
      continue;
    }
    // Converged: rebuild around the best point while restarts still pay off.
    const double best = search.best().f;
    const bool improved = restarts == 0 || best < best_at_restart - 1e-12 * (1.0 + std::abs(best));
    if (!improved || restarts >= options.restarts) break;
    best_at_restart = best;
    ++restarts;
    tracker.note_restart();
    const Vertex centre = search.best();
    search.build_simplex(centre.x, centre.f);
  }
  return tracker.result();
}

}  // namespace mirsplan

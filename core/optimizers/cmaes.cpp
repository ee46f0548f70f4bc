#include "optimizers/cmaes.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include <Eigen/Dense>

#include <mirsplan/random.h>

namespace mirsplan {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Standard normal deviates by Box–Muller, so the stream is the same on every
// standard library (std::normal_distribution's is not).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : random_(seed) {}
  Random& random() { return random_; }
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(1.0 - random_.uniform()));  // 1 - u in (0, 1]
    const double angle = 2.0 * M_PI * random_.uniform();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  Random random_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// The box and its unit cube: x_j = lower_j + side_j y_j.
struct UnitBox {
  explicit UnitBox(const OptimizationProblem& p) : problem(p), lower(p.lower), upper(p.upper) {}
  std::vector<double> point(const VectorXd& y) const {
    std::vector<double> x(lower.size());
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = lower[j] + (upper[j] - lower[j]) * y[j];
    problem.clamp_into_box(x);
    return x;
  }
  VectorXd unit(const std::vector<double>& x) const {
    VectorXd y(static_cast<Eigen::Index>(x.size()));
    for (std::size_t j = 0; j < x.size(); ++j)
      y[j] = upper[j] > lower[j] ? std::clamp((x[j] - lower[j]) / (upper[j] - lower[j]), 0.0, 1.0)
                                 : 0.0;
    return y;
  }
  double side(int j) const { return upper[j] - lower[j]; }
  const OptimizationProblem& problem;
  std::vector<double> lower, upper;
};

// The strategy parameters for dimension n and population lambda (tutorial, table 1).
struct Strategy {
  Strategy(int n, int population) : lambda(population), mu(population / 2), weights(mu) {
    for (int i = 0; i < mu; ++i) weights[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
    weights /= weights.sum();
    mueff = 1.0 / weights.squaredNorm();
    cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n);
    cs = (mueff + 2) / (n + mueff + 5);
    c1 = 2 / ((n + 1.3) * (n + 1.3) + mueff);
    cmu = std::min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) * (n + 2) + mueff));
    damps = 1 + 2 * std::max(0.0, std::sqrt((mueff - 1) / (n + 1)) - 1) + cs;
    chi_n = std::sqrt(n) * (1 - 1.0 / (4 * n) + 1.0 / (21.0 * n * n));
  }
  int lambda, mu;
  VectorXd weights;
  double mueff, cc, cs, c1, cmu, damps, chi_n;
};

// One CMA-ES run from `mean` until one of its stopping criteria or a budget.
void run(const UnitBox& box, EvaluationTracker& f, Normal& normal, VectorXd mean, int lambda,
         double tolerance) {
  const int n = static_cast<int>(mean.size());
  const Strategy s(n, lambda);
  double sigma = Cmaes::kInitialStep;
  MatrixXd C = MatrixXd::Identity(n, n), B = MatrixXd::Identity(n, n);
  VectorXd D = VectorXd::Ones(n), pc = VectorXd::Zero(n), ps = VectorXd::Zero(n), z(n);
  std::vector<VectorXd> y(lambda);
  std::vector<double> cost(lambda);
  std::vector<int> order(lambda);
  std::deque<double> best_history;
  const std::size_t history_length = 10 + static_cast<std::size_t>(std::ceil(30.0 * n / lambda));
  for (long generation = 1;; ++generation) {
    for (int k = 0; k < lambda; ++k) {
      for (int i = 0; i < n; ++i) z[i] = normal();
      y[k] = (mean + sigma * (B * D.cwiseProduct(z))).cwiseMax(0.0).cwiseMin(1.0);
      cost[k] = f(box.point(y[k]).data());
      if (f.should_stop()) return;
    }
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] < cost[b]; });

    const VectorXd old = mean;
    mean.setZero();
    for (int i = 0; i < s.mu; ++i) mean += s.weights[i] * y[order[i]];
    const VectorXd step = (mean - old) / sigma;
    const MatrixXd inv_sqrt_c = B * D.cwiseInverse().asDiagonal() * B.transpose();
    ps = (1 - s.cs) * ps + std::sqrt(s.cs * (2 - s.cs) * s.mueff) * (inv_sqrt_c * step);
    const bool hsig = ps.norm() / std::sqrt(1 - std::pow(1 - s.cs, 2.0 * generation)) / s.chi_n <
                      1.4 + 2.0 / (n + 1);
    pc = (1 - s.cc) * pc;
    if (hsig) pc += std::sqrt(s.cc * (2 - s.cc) * s.mueff) * step;
    MatrixXd rank_mu = MatrixXd::Zero(n, n);
    for (int i = 0; i < s.mu; ++i) {
      const VectorXd d = (y[order[i]] - old) / sigma;
      rank_mu += s.weights[i] * d * d.transpose();
    }
    C = (1 - s.c1 - s.cmu) * C +
        s.c1 * (pc * pc.transpose() + (hsig ? 0.0 : s.cc * (2 - s.cc)) * C) + s.cmu * rank_mu;
    C = 0.5 * (C + C.transpose());
    sigma *= std::exp((s.cs / s.damps) * (ps.norm() / s.chi_n - 1));

    const Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(C);
    if (eigen.info() != Eigen::Success) return;
    const VectorXd& lambdas = eigen.eigenvalues();  // ascending
    if (!(lambdas[0] > 0) || lambdas[n - 1] > Cmaes::kMaxCondition * lambdas[0]) return;
    D = lambdas.cwiseSqrt();
    B = eigen.eigenvectors();

    // TolX: every coordinate's spread below the tolerance (mm).
    bool converged = true;
    for (int j = 0; j < n && converged; ++j)
      converged = sigma * std::max(std::sqrt(C(j, j)), std::abs(pc[j])) * box.side(j) < tolerance;
    if (converged) return;
    if (sigma * D.maxCoeff() > Cmaes::kMaxSpread) return;  // TolUpX
    // TolFun: the best costs of the last generations, and this generation's costs, all alike.
    best_history.push_back(cost[order[0]]);
    if (best_history.size() > history_length) best_history.pop_front();
    const double flat = Cmaes::kFlat * (1 + std::abs(cost[order[0]]));
    const auto [low, high] = std::minmax_element(best_history.begin(), best_history.end());
    if (best_history.size() == history_length && *high - *low <= flat &&
        cost[order[lambda - 1]] - cost[order[0]] <= flat)
      return;
  }
}

}  // namespace

OptimizerResult Cmaes::minimize(const OptimizationProblem& problem, const OptimizerOptions& options,
                                const RunControl& control) const {
  EvaluationTracker tracker(problem, options, control);
  const UnitBox box(problem);
  std::vector<double> x0 = problem.x0;
  problem.clamp_into_box(x0);
  tracker(x0.data());
  const int n = problem.dimension;
  if (n == 0) return tracker.result();
  // Its own stream: x0 is drawn by the planner from the same seed.
  Normal normal(options.seed ^ 0x5851F42D4C957F2Dull);
  int lambda = 4 + static_cast<int>(std::floor(3 * std::log(n)));
  VectorXd mean = box.unit(x0);
  for (int restart = 0; !tracker.should_stop(); ++restart) {
    if (restart > 0) {
      tracker.note_restart();
      lambda = std::min(2 * lambda, kMaxPopulation);
      for (int j = 0; j < n; ++j) mean[j] = normal.random().uniform();
    }
    run(box, tracker, normal, mean, lambda, options.tolerance);
  }
  return tracker.result();
}

}  // namespace mirsplan

// The checks every optimiser's tests make on its results: the box, the
// budget, cancellation and the time limit.
#pragma once

#include <atomic>

#include <gtest/gtest.h>

#include <mirsplan/cancellation.h>
#include <mirsplan/optimizer.h>

#include "tests/support/box_problems.h"

namespace mirsplan::test {

// At least one point was tried, and every one lies in [lo, hi]^n.
inline void expect_inside(const Points& tried, double lo, double hi) {
  ASSERT_FALSE(tried.empty());
  for (const auto& x : tried)
    for (double v : x) {
      ASSERT_GE(v, lo);
      ASSERT_LE(v, hi);
    }
}

// Within the budget, never above the start, and a history that runs from the
// first evaluation to the result.
inline void expect_within_budget(const OptimizerResult& r, long budget) {
  EXPECT_LE(r.evaluations, budget) << budget;
  EXPECT_LE(r.cost, r.initial_cost) << budget;
  ASSERT_FALSE(r.convergence.empty()) << budget;
  EXPECT_EQ(r.convergence.front().evaluation, 1) << budget;
  EXPECT_EQ(r.convergence.back().cost, r.cost) << budget;
}

// Cancelled at the n-th evaluation (the token is checked before every one),
// with the best point so far, whose cost is the objective's there.
inline void expect_cancelled_at(const OptimizationProblem& p, const OptimizerResult& r, long n) {
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.evaluations, n);
  EXPECT_LT(r.cost, r.initial_cost);
  EXPECT_EQ(p.objective(r.x.data()), r.cost);
}

// Runs minimize(problem, control) on cancelling_problem, whose 40th
// evaluation cancels the control's token: it stops there with the best so far.
template <class Minimize>
void expect_cancellation_honoured(Minimize minimize) {
  CancellationToken cancel;
  std::atomic<long> calls{0};
  const OptimizationProblem p = cancelling_problem(40, cancel, calls);
  RunControl control;
  control.cancel = &cancel;
  const OptimizerResult r = minimize(p, control);
  EXPECT_EQ(calls.load(), 40);  // before expect_cancelled_at evaluates once more
  expect_cancelled_at(p, r, 40);
}

// Stopped by time_limit_ms short of the budget, never above the start.
inline void expect_timed_out(const OptimizerResult& r, long budget) {
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(r.evaluations, budget);
  EXPECT_LE(r.cost, r.initial_cost);
}

}  // namespace mirsplan::test

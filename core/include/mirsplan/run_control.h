// How a caller follows and steers one run, a plan or a minimisation: progress
// reports, cancellation and the threads it may use. plan() hands its caller's
// control to the optimiser unchanged.
#pragma once

#include <functional>

#include <mirsplan/cancellation.h>
#include <mirsplan/task_runner.h>

namespace mirsplan {

struct Progress {
  long evaluations = 0;
  double best_cost = 0.0;
  int restarts = 0;
  double elapsed_ms = 0.0;
};

struct RunControl {
  // Called after every evaluation, never from two threads at once.
  std::function<void(const Progress&)> progress;
  const CancellationToken* cancel = nullptr;
  // Threads for the run's parallel starts; none = the calling thread only.
  const TaskRunner* runner = nullptr;
};

}  // namespace mirsplan

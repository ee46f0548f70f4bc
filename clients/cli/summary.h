// The human-readable lines the CLI prints on stderr about a plan.
#pragma once

#include <cstdio>

#include <mirsplan/planner.h>

namespace mirsplan::cli {

void print_summary(std::FILE* out, const PlanResult& result, const Scene& scene);
void print_depths(std::FILE* out, const std::vector<double>& max_by_object, const Scene& scene);

// Prints progress at most once a second.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool enabled) : enabled_(enabled) {}
  void operator()(const Progress& p);

 private:
  bool enabled_;
  double next_ms_ = 1000.0;
};

}  // namespace mirsplan::cli

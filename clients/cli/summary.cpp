#include "clients/cli/summary.h"

namespace mirsplan::cli {

void print_depths(std::FILE* out, const std::vector<double>& max_by_object, const Scene& scene) {
  std::fputs("max penetration by object (mm):", out);
  bool any = false;
  for (std::size_t o = 0; o < max_by_object.size(); ++o) {
    if (max_by_object[o] <= 0.0) continue;
    const Object& object = scene.objects()[o];
    std::fprintf(out, "\n  %-20s %8.3f", object.name.c_str(), max_by_object[o]);
    if (object.max_penetration)
      std::fprintf(out, "   (limit %.3f%s)", *object.max_penetration,
                   max_by_object[o] > *object.max_penetration ? ", EXCEEDED" : "");
    any = true;
  }
  std::fputs(any ? "\n" : " none: the path touches no organ\n", out);
}

void print_summary(std::FILE* out, const PlanResult& r, const Scene& scene) {
  const double change =
      r.initial_cost > 0 ? 100.0 * (r.cost - r.initial_cost) / r.initial_cost : 0.0;
  std::fprintf(out,
               "plan %s%s: G = %.3f (initial %.3f, %+.1f %%), G/S = %.4f, %ld evaluations, "
               "%d restarts, %.0f ms\n",
               r.status == PlanStatus::cancelled ? "cancelled" : "succeeded",
               r.timed_out ? " (time limit reached)" : "", r.cost, r.initial_cost, change,
               r.cost_per_step, r.evaluations, r.restarts, r.elapsed_ms);
  std::fprintf(out, "feasible: %s\n", r.feasible ? "yes" : "no");
  print_depths(out, r.max_penetration_by_object, scene);
}

void ProgressPrinter::operator()(const Progress& p) {
  if (!enabled_ || p.elapsed_ms < next_ms_) return;
  next_ms_ = p.elapsed_ms + 1000.0;
  std::fprintf(stderr, "  %8ld evaluations   best G %.3f   restarts %d   %.1f s\n", p.evaluations,
               p.best_cost, p.restarts, p.elapsed_ms / 1000.0);
}

}  // namespace mirsplan::cli

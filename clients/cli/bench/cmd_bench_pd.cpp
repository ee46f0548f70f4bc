// mirsplan bench pd: the time of one cost evaluation G (150 penetration
// queries per object part) with the default engine against a plain-libccd
// baseline (core/baseline/pd_baseline.h), on fixed random trajectories; the
// default engine's error against the exact reference; and how G's time grows
// with points per organ and with the number of organs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <mirsplan/cost.h>
#include <mirsplan/reference_depth.h>
#include <mirsplan/synthetic_scene.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/bench_workloads.h"
#include "clients/cli/bench/pd_baseline.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

using Clock = std::chrono::steady_clock;

// The defaults keep the whole default run within about three minutes on the
// 2-core machine docs/benchmarks.md's numbers come from (the baseline dominates).
constexpr int kDefaultTrajectories = 100;
constexpr int kDefaultRepeats = 5;
// The reference check: every pose of the first few trajectories, against every
// part that either method finds overlapping, at most this many pairs (evenly
// thinned): the reference builds a qhull of |probe| x |hull| points per pair.
constexpr int kReferenceTrajectories = 3;
constexpr int kMaxReferencePairs = 200;
constexpr int kScalingOrganPoints = 100;

struct Machine {
  long cores = 0;
  std::string cpu = "unknown";
};

Machine machine() {
  Machine m;
  m.cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return m;
}

template <class Cost>
double time_ms(const Cost& cost, const std::vector<std::vector<Vec3>>& trajectories,
               std::vector<double>* g) {
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < trajectories.size(); ++i)
    (*g)[i] = cost.trajectory_cost(trajectories[i]);
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::size_t point_count(const SceneSpec& spec) {
  std::size_t n = 0;
  for (const ObjectSpec& o : spec.objects)
    for (const PartSpec& p : o.parts) n += p.points.size();
  return n;
}

struct CompareRow {
  std::string scene;
  std::size_t objects = 0, parts = 0, points = 0;
  int trajectories = 0, repeats = 0;
  double engine_ms = 0, baseline_ms = 0;  // per G, median of the repeats
  double max_abs_g_diff = 0;              // max over trajectories |G_a - G_b|
  std::optional<double> max_error;        // (a) vs the reference, mm, per part
  std::optional<double> baseline_max_error;
  int reference_pairs = 0, reference_overlapping = 0;
};

struct Reference {
  std::optional<double> max_error, baseline_max_error;
  int pairs = 0, overlapping = 0;
};

// Per pose and part: (a)'s depth against reference_penetration_depth of the
// prism's vertices and the hull's vertices.
Reference check_reference(const Workload& w, const PenetrationEngine& engine,
                          const bench::PlainCcdBaseline& baseline,
                          const std::vector<std::vector<Vec3>>& trajectories) {
  Reference r;
  if (w.request.probe.shape != ProbeShape::prism) return r;  // the reference is for prisms only
  struct Pair {
    Vec3 tip;
    int object, part;
    double a, b;
  };
  std::vector<Pair> pairs;
  const auto& objects = w.scene.objects();
  const std::size_t count = std::min<std::size_t>(kReferenceTrajectories, trajectories.size());
  for (std::size_t t = 0; t < count; ++t)
    for (const Vec3& tip : trajectories[t]) {
      const ProbePose pose(w.request.probe, w.request.entry_point, tip);
      for (std::size_t o = 0; o < objects.size(); ++o)
        for (std::size_t p = 0; p < objects[o].parts.size(); ++p) {
          const double a = engine.penetration_depth(pose, objects[o].parts[p]).depth;
          const double b = baseline.penetration_depth(pose, int(o), int(p));
          if (a > 0.0 || b > 0.0) pairs.push_back({tip, int(o), int(p), a, b});
        }
    }
  const std::size_t stride = (pairs.size() + kMaxReferencePairs - 1) / kMaxReferencePairs;
  double max_error = 0.0, baseline_max_error = 0.0;
  for (std::size_t i = 0; i < pairs.size(); i += std::max<std::size_t>(stride, 1)) {
    const Pair& pair = pairs[i];
    const ProbePose pose(w.request.probe, w.request.entry_point, pair.tip);
    std::vector<Vec3> prism;
    for (int k = 0; k < pose.vertex_count(); ++k) prism.push_back(pose.vertex(k));
    const double exact =
        reference_penetration_depth(prism, objects[pair.object].parts[pair.part].hull.vertices());
    max_error = std::max(max_error, std::abs(pair.a - exact));
    baseline_max_error = std::max(baseline_max_error, std::abs(pair.b - exact));
    ++r.pairs;
    if (exact > 0.0) ++r.overlapping;
  }
  r.max_error = max_error;
  r.baseline_max_error = baseline_max_error;
  return r;
}

CompareRow compare(const Workload& w, int n, int repeats) {
  const auto engine = make_engine(kDefaultEngine);
  const CostFunction cost(w.scene, w.request.probe, w.request.entry_point, *engine);
  const bench::PlainCcdBaseline baseline(w.spec, w.request.probe, w.request.entry_point);
  const auto trajectories = bench::random_trajectories(w.request, n);
  std::vector<double> ga(n), gb(n), ta, tb;
  for (int r = 0; r < repeats; ++r) {  // alternating: a, b, a, b, ...
    ta.push_back(time_ms(cost, trajectories, &ga));
    tb.push_back(time_ms(baseline, trajectories, &gb));
  }
  CompareRow row;
  row.scene = w.label;
  row.objects = w.scene.objects().size();
  row.parts = w.scene.part_count();
  row.points = point_count(w.spec);
  row.trajectories = n;
  row.repeats = repeats;
  row.engine_ms = median(ta) / n;
  row.baseline_ms = median(tb) / n;
  for (int i = 0; i < n; ++i)
    row.max_abs_g_diff = std::max(row.max_abs_g_diff, std::abs(ga[i] - gb[i]));
  const Reference ref = check_reference(w, *engine, baseline, trajectories);
  row.max_error = ref.max_error;
  row.baseline_max_error = ref.baseline_max_error;
  row.reference_pairs = ref.pairs;
  row.reference_overlapping = ref.overlapping;
  return row;
}

struct ScalingRow {
  std::string group;  // "points" or "organs"
  int organs = 0, points_per_organ = 0;
  std::size_t parts = 0;
  std::optional<double> engine_ms;  // absent when skipped
  double ratio_to_first = 0;
  std::string skipped;  // why, when skipped
};

// (a) only, on the first row's request (entry, start, goal and box) and so
// on the very same trajectories for every row of the group.
std::vector<ScalingRow> scaling(const std::string& group, const std::vector<int>& values, int n,
                                int repeats, bool as_json) {
  std::vector<ScalingRow> rows;
  std::optional<PlanRequest> request;
  std::vector<std::vector<Vec3>> trajectories;
  std::optional<double> first_ms;
  for (int value : values) {
    SyntheticAbdomenOptions options;
    if (group == "points")
      options.points = value;
    else
      options.organs = value, options.points = kScalingOrganPoints;
    ScalingRow row;
    row.group = group;
    row.organs = options.organs;
    row.points_per_organ = options.points;
    try {
      const SyntheticAbdomen abdomen = make_synthetic_abdomen(options);
      const Scene scene = Scene::build(abdomen.scene);
      if (!request) {
        request = abdomen.request;
        trajectories = bench::random_trajectories(*request, n);
      }
      const auto engine = make_engine(kDefaultEngine);
      const CostFunction cost(scene, request->probe, request->entry_point, *engine);
      std::vector<double> g(n), t;
      for (int r = 0; r < repeats; ++r) t.push_back(time_ms(cost, trajectories, &g));
      row.parts = scene.part_count();
      row.engine_ms = median(t) / n;
      if (!first_ms) first_ms = row.engine_ms;
      row.ratio_to_first = *row.engine_ms / *first_ms;
    } catch (const std::invalid_argument& e) {
      row.skipped = std::string("the synthetic generator refuses it: ") + e.what();
    }
    if (!as_json) {
      if (row.engine_ms)
        std::printf("%-7s %7d %9d %6zu %12.4f %9.2f\n", group.c_str(), row.organs,
                    row.points_per_organ, row.parts, *row.engine_ms, row.ratio_to_first);
      else
        std::printf("%-7s %7d %9d   skipped (%s)\n", group.c_str(), row.organs,
                    row.points_per_organ, row.skipped.c_str());
      std::fflush(stdout);
    } else {
      std::fprintf(stderr, "  %s row %d done\n", group.c_str(), value);
    }
    rows.push_back(row);
  }
  return rows;
}

api::json optional_number(const std::optional<double>& v) {
  return v ? api::json(*v) : api::json(nullptr);
}

void print_compare(const CompareRow& r) {
  std::printf("%s: %zu objects, %zu parts, %zu points\n", r.scene.c_str(), r.objects, r.parts,
              r.points);
  std::printf("  G time, ms per G (median of %d repeats over %d trajectories):\n", r.repeats,
              r.trajectories);
  std::printf("    (a) %-28s %12.4f\n", kDefaultEngine, r.engine_ms);
  std::printf("    (b) %-28s %12.4f\n", "plain libccd (raw points)", r.baseline_ms);
  std::printf("    ratio b/a                        %12.2f\n", r.baseline_ms / r.engine_ms);
  if (r.max_error)
    std::printf(
        "  max |PD_a - reference|  %.3g mm  (%d pose-part pairs, %d overlapping, first %d "
        "trajectories)\n"
        "  max |PD_b - reference|  %.3g mm  (for information)\n",
        *r.max_error, r.reference_pairs, r.reference_overlapping,
        std::min(kReferenceTrajectories, r.trajectories), *r.baseline_max_error);
  else
    std::printf("  max |PD_a - reference|  n/a (the reference is for the prism probe only)\n");
  std::printf("  max |G_a - G_b|         %.3g  (over the %d trajectories, for information)\n\n",
              r.max_abs_g_diff, r.trajectories);
  std::fflush(stdout);
}

api::json compare_json(const CompareRow& r) {
  return {{"kind", "engines"},
          {"scene", r.scene},
          {"objects", r.objects},
          {"parts", r.parts},
          {"points", r.points},
          {"degree", bench::kTrajectoryDegree},
          {"steps", bench::kTrajectorySteps},
          {"trajectories", r.trajectories},
          {"repeats", r.repeats},
          {"engine", kDefaultEngine},
          {"engine_ms_per_g", r.engine_ms},
          {"baseline_ms_per_g", r.baseline_ms},
          {"ratio", r.baseline_ms / r.engine_ms},
          {"max_error", optional_number(r.max_error)},
          {"baseline_max_error", optional_number(r.baseline_max_error)},
          {"reference_pairs", r.reference_pairs},
          {"reference_overlapping", r.reference_overlapping},
          {"max_abs_g_diff", r.max_abs_g_diff}};
}

api::json scaling_json(const ScalingRow& r) {
  api::json row = {
      {"kind", "scaling"},
      {"group", r.group},
      {"organs", r.organs},
      {"points_per_organ", r.points_per_organ},
      {"parts", r.parts},
      {"engine", kDefaultEngine},
      {"engine_ms_per_g", optional_number(r.engine_ms)},
      {"ratio_to_first", r.engine_ms ? api::json(r.ratio_to_first) : api::json(nullptr)}};
  if (!r.skipped.empty()) row["skipped"] = r.skipped;
  return row;
}

}  // namespace

int bench_pd(Arguments& args) {
  std::optional<WorkloadFiles> given;
  int n = kDefaultTrajectories, repeats = kDefaultRepeats;
  bool as_json = false;
  return run_command(
      "bench pd",
      [&] {
        given = workload_files(args);
        n = static_cast<int>(args.integer("trajectories", kDefaultTrajectories, 1, 100000));
        repeats = static_cast<int>(args.integer("repeats", kDefaultRepeats, 1, 1000));
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        const std::vector<Workload> workloads = example_and(given);

        const Machine m = machine();
        std::FILE* header = as_json ? stderr : stdout;
        std::fprintf(header, "machine: %ld cores (nproc), %s\n", m.cores, m.cpu.c_str());
        std::fprintf(
            header,
            "bench pd: %d fixed random trajectories (seed %llu) of degree %d at %d steps, %d "
            "repeat(s), "
            "median; (a) engine \"%s\" vs (b) plain libccd: ccdGJKPenetration, brute-force support "
            "over every part's raw points, no culling, no warm start, libccd default tolerances, "
            "max_iterations %lu%s\n\n",
            n, static_cast<unsigned long long>(bench::kTrajectorySeed), bench::kTrajectoryDegree,
            bench::kTrajectorySteps, repeats, kDefaultEngine, bench::kBaselineMaxIterations,
            n == kDefaultTrajectories && repeats == kDefaultRepeats ? " (the defaults)" : "");
        std::fflush(header);

        api::json rows = api::json::array();
        rows.push_back({{"kind", "machine"}, {"nproc", m.cores}, {"cpu", m.cpu}});
        for (const Workload& w : workloads) {
          const CompareRow row = compare(w, n, repeats);
          if (as_json) {
            rows.push_back(compare_json(row));
            std::fprintf(stderr, "  %s done\n", w.label.c_str());
          } else {
            print_compare(row);
          }
        }

        if (!as_json) {
          std::printf(
              "scaling, (a) only, synthetic abdomen; each group on its first row's request and "
              "trajectories\n");
          std::printf("%-7s %7s %9s %6s %12s %9s\n", "group", "organs", "points/o", "parts",
                      "ms_per_G", "x_first");
          std::fflush(stdout);
        }
        for (const ScalingRow& r : scaling("points", {3000, 30000, 300000}, n, repeats, as_json))
          rows.push_back(scaling_json(r));
        for (const ScalingRow& r : scaling("organs", {10, 100, 1000}, n, repeats, as_json))
          rows.push_back(scaling_json(r));
        if (as_json) std::cout << rows.dump(1) << "\n";
        return 0;
      });
}

}  // namespace mirsplan::cli

// mirsplan bench fidelity: how often the convex model and the true organ
// surfaces disagree (issue 28, item 4), along the plan of each request and
// along random paths from its start to its goal through its box (interior
// control points uniform in the box, a fixed seed), counted per organ.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <utility>

#include <mirsplan/api/fidelity.h>
#include <mirsplan/random.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/plan_inputs.h"

namespace mirsplan::cli {
namespace {

api::FidelityPath path_through(const PlanRequest& request,
                               const std::vector<Vec3>& control_points) {
  return api::fidelity_path_along(request.entry_point, request.probe, request.engine,
                                  control_points, request.steps);
}

std::vector<Vec3> random_control_points(const PlanRequest& request, Random& random) {
  std::vector<Vec3> points = {request.start};
  const Box& box = request.bounding_box;
  for (int i = 1; i < request.degree; ++i)
    points.emplace_back(random.uniform(box.min.x(), box.max.x()),
                        random.uniform(box.min.y(), box.max.y()),
                        random.uniform(box.min.z(), box.max.z()));
  points.push_back(request.goal);
  return points;
}

struct Tally {
  std::vector<FidelityCounts> by_object;
  FidelityCounts total;
  long poses = 0;
  explicit Tally(std::size_t objects) : by_object(objects) {}
  void add(const std::vector<FidelityCounts>& counts, const FidelityCounts& all, long n) {
    for (std::size_t o = 0; o < counts.size(); ++o) by_object[o].add(counts[o]);
    total.add(all);
    poses += n;
  }
  void add(const FidelityReport& r) {
    add(r.by_object, r.total, static_cast<long>(r.poses.size()));
  }
  void add(const Tally& t) { add(t.by_object, t.total, t.poses); }
};

void print_tally(const char* title, const Tally& t, const Scene& scene) {
  std::printf("%s: %ld poses\n%-18s %8s %8s %7s %8s\n", title, t.poses, "organ", "pairs", "phantom",
              "missed", "rate");
  for (std::size_t o = 0; o < t.by_object.size(); ++o)
    if (t.by_object[o].pairs > 0)
      std::printf("%-18s %8ld %8ld %7ld %7.2f%%\n", scene.objects()[o].name.c_str(),
                  t.by_object[o].pairs, t.by_object[o].phantom, t.by_object[o].missed,
                  100 * t.by_object[o].rate());
  std::printf("%-18s %8ld %8ld %7ld %7.2f%%\n\n", "all", t.total.pairs, t.total.phantom,
              t.total.missed, 100 * t.total.rate());
}

api::json tally_json(const Tally& t, const Scene& scene) {
  api::json by_object = api::json::object();
  for (std::size_t o = 0; o < t.by_object.size(); ++o)
    by_object[scene.objects()[o].name] = api::fidelity_counts_to_json(t.by_object[o]);
  return {{"poses", t.poses},
          {"totals", api::fidelity_counts_to_json(t.total)},
          {"by_object", by_object}};
}

}  // namespace

int bench_fidelity(Arguments& args) {
  std::string manifest_path, scene_path;
  std::vector<std::string> request_paths;
  long paths = 0, seed = 0;
  bool as_json = false;
  return run_command(
      "bench fidelity",
      [&] {
        manifest_path = args.required("manifest");
        scene_path = args.required("scene");
        // Empty items ("a.json,,b.json", a trailing comma) are skipped.
        for (std::string& path : split(args.required("requests"), ','))
          if (!path.empty()) request_paths.push_back(std::move(path));
        paths = args.integer("paths", 500, 0, 100000);
        seed = args.integer("seed", 1, 0, 1L << 40);
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        const auto started = std::chrono::steady_clock::now();
        const Scene scene = load_scene(scene_path);
        const api::SourceDistances distances(scene, load_sources(manifest_path));
        const ThreadPool pool(hardware_threads());
        Tally planned(scene.objects().size()), random_paths(scene.objects().size());
        for (const std::string& request_path : request_paths) {
          const api::json doc = load_document(request_path, "plan request");
          const PlanRequest request = validated("plan request '" + request_path + "'", [&] {
            return api::parse_plan_request(doc, scene);
          });
          const PlanResult result = plan(scene, request);
          planned.add(api::measure_path_fidelity(scene, distances,
                                                 path_through(request, result.control_points)));
          std::vector<std::vector<Vec3>> controls;
          Random random(static_cast<std::uint64_t>(seed));
          for (long p = 0; p < paths; ++p)
            controls.push_back(random_control_points(request, random));
          std::vector<FidelityReport> reports(controls.size());
          pool.run(static_cast<int>(controls.size()), [&](int i) {
            reports[i] =
                api::measure_path_fidelity(scene, distances, path_through(request, controls[i]));
          });
          for (const FidelityReport& r : reports) random_paths.add(r);
          std::fprintf(stderr, "%s: planned (G %.3f) and %ld random paths measured\n",
                       request_path.c_str(), result.cost, paths);
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        Tally all = planned;
        all.add(random_paths);
        if (as_json) {
          std::cout << api::json{{"plans", tally_json(planned, scene)},
                                 {"random_paths", tally_json(random_paths, scene)},
                                 {"all", tally_json(all, scene)},
                                 {"paths_per_request", paths},
                                 {"seed", seed},
                                 {"seconds", seconds}}
                           .dump(1)
                    << "\n";
          return 0;
        }
        print_tally("the requests' plans", planned, scene);
        print_tally("random paths", random_paths, scene);
        print_tally("all", all, scene);
        std::printf("%ld random paths a request, seed %ld, %.1f s on %d threads\n", paths, seed,
                    seconds, pool.concurrency());
        return 0;
      });
}

}  // namespace mirsplan::cli

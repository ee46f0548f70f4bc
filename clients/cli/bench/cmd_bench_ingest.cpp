// mirsplan bench ingest: where the time of taking in a large scene goes
// (issue 10, item 4), each stage the way the server ran it before and the
// way it runs it now, side by side in one run: the JSON tree or the text
// reader, hulls one by one or on a pool, the stored text as the tree's dump
// or written directly. The default scene is scene-gen --points 100000 (10
// organs, 19 parts, 1,000,000 points). Medians of --repeats runs, wall clock.
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include <mirsplan/api/documents.h>
#include <mirsplan/scene.h>
#include <mirsplan/synthetic_scene.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

double time_ms(const std::function<void()>& run) {
  const auto start = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

struct Stage {
  const char* name;
  std::function<void()> before, after;  // after may be empty: one way only
  std::vector<double> before_ms, after_ms;
};

}  // namespace

int bench_ingest(Arguments& args) {
  std::optional<std::string> scene_path;
  int points = 100000, repeats = 5;
  bool as_json = false;
  return run_command(
      "bench ingest",
      [&] {
        scene_path = args.value("scene");
        points = static_cast<int>(args.integer("points", points, kMinOrganPoints, kMaxOrganPoints));
        repeats = static_cast<int>(args.integer("repeats", repeats, 1, 100));
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        std::string text;
        if (scene_path) {
          text =
              validated("scene '" + *scene_path + "'", [&] { return read_text_file(*scene_path); });
        } else {
          SyntheticAbdomenOptions options;
          options.points = points;
          text = api::scene_text(make_synthetic_abdomen(options).scene);
        }
        const SceneSpec spec = validated("scene", [&] { return api::parse_scene_text(text); });
        std::size_t point_count = 0, parts = 0;
        std::vector<const PartSpec*> part_specs;
        for (const ObjectSpec& o : spec.objects)
          for (const PartSpec& p : o.parts)
            point_count += p.points.size(), part_specs.push_back(&p);
        parts = part_specs.size();
        const ThreadPool pool(hardware_threads());
        const Scene scene = Scene::build(spec, &pool);
        std::vector<Box> boxes;
        std::vector<PartRef> refs;
        for (std::size_t o = 0; o < scene.objects().size(); ++o)
          for (std::size_t p = 0; p < scene.objects()[o].parts.size(); ++p)
            boxes.push_back(scene.objects()[o].parts[p].bounds),
                refs.push_back({static_cast<int>(o), static_cast<int>(p)});

        std::vector<Stage> stages;
        stages.push_back({"parse (JSON tree -> text reader)",
                          [&] { (void)api::parse_scene(api::parse_json_text(text)); },
                          [&] { (void)api::read_valid_scene_text(text); },
                          {},
                          {}});
        stages.push_back({"hulls + lookup tables (1 thread -> pool)",
                          [&] {
                            for (const PartSpec* p : part_specs) (void)ConvexHull::build(p->points);
                          },
                          [&] {
                            pool.run(static_cast<int>(parts), [&](int i) {
                              (void)ConvexHull::build(
                                  part_specs[static_cast<std::size_t>(i)]->points);
                            });
                          },
                          {},
                          {}});
        stages.push_back({"broad phase", [&] { (void)BroadPhase(boxes, refs); }, nullptr, {}, {}});
        stages.push_back({"Scene::build (1 thread -> pool)",
                          [&] { (void)Scene::build(spec); },
                          [&] { (void)Scene::build(spec, &pool); },
                          {},
                          {}});
        stages.push_back({"stored text (tree dump -> direct)",
                          [&] { (void)api::scene_to_json(spec).dump(); },
                          [&] { (void)api::scene_text(spec); },
                          {},
                          {}});
        for (int r = 0; r < repeats; ++r)
          for (Stage& s : stages) {
            s.before_ms.push_back(time_ms(s.before));
            if (s.after) s.after_ms.push_back(time_ms(s.after));
          }

        if (as_json) {
          api::json rows = api::json::array();
          for (const Stage& s : stages)
            rows.push_back({{"stage", s.name},
                            {"before_ms", median(s.before_ms)},
                            {"after_ms", s.after ? api::json(median(s.after_ms)) : api::json()}});
          emit_document("", {{"points", point_count},
                             {"parts", parts},
                             {"bytes", text.size()},
                             {"threads", pool.concurrency()},
                             {"repeats", repeats},
                             {"stages", rows}});
          return 0;
        }
        std::printf(
            "scene: %zu objects, %zu parts, %zu points, %.1f MB; pool of %d threads; "
            "median of %d runs\n",
            spec.objects.size(), parts, point_count, text.size() / 1e6, pool.concurrency(),
            repeats);
        std::printf("%-44s %10s %10s %7s\n", "stage", "before ms", "after ms", "ratio");
        for (const Stage& s : stages) {
          const double before = median(s.before_ms);
          if (s.after) {
            const double after = median(s.after_ms);
            std::printf("%-44s %10.0f %10.0f %6.1fx\n", s.name, before, after, before / after);
          } else {
            std::printf("%-44s %10.0f %10s %7s\n", s.name, before, "", "");
          }
        }
        return 0;
      });
}

}  // namespace mirsplan::cli

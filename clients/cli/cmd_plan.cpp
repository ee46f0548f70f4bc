// mirsplan plan: optimise a trajectory for a scene and a plan request.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <functional>
#include <optional>

#include <mirsplan/planner.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/interrupt.h"
#include "clients/cli/summary.h"

namespace mirsplan::cli {

int run_plan(Arguments& args) {
  std::string scene_path, request_path, out;
  bool quiet = false;
  return run_command(
      "plan",
      [&] {
        scene_path = args.required("scene");
        request_path = args.required("request");
        out = args.value("out").value_or("");
        quiet = args.flag("quiet");
        args.finish();
      },
      [&]() -> int {
        const Scene scene = load_scene(scene_path);
        const api::json doc = load_document(request_path, "plan request");
        const PlanRequest request = validated("plan request '" + request_path + "'",
                                              [&] { return api::parse_plan_request(doc, scene); });
        CancellationToken interrupt;
        std::optional<InterruptCancels> ctrl_c(std::in_place, interrupt);
        ProgressPrinter progress(!quiet);
        if (!quiet)
          std::fprintf(stderr,
                       "planning: %zu objects, %zu parts, degree %d, %d steps, %s, engine %s\n",
                       scene.objects().size(), scene.part_count(), request.degree, request.steps,
                       request.optimizer.method.c_str(), request.engine.c_str());
        // The plan's parallel starts use every core.
        const ThreadPool pool(hardware_threads());
        const PlanResult result = plan(scene, request, {std::ref(progress), &interrupt, &pool});
        ctrl_c.reset();
        emit_document(out, api::plan_result_to_json(result, scene));
        print_summary(stderr, result, scene);
        return result.status == PlanStatus::cancelled ? 130 : 0;
      });
}

}  // namespace mirsplan::cli

// mirsplan evaluate: cost and trace of a given trajectory, no optimisation.
#include <cstdio>
#include <exception>

#include <mirsplan/planner.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/summary.h"

namespace mirsplan::cli {

int run_evaluate(Arguments& args) {
  std::string scene_path, request_path, out;
  return run_command(
      "evaluate",
      [&] {
        scene_path = args.required("scene");
        request_path = args.required("request");
        out = args.value("out").value_or("");
        args.finish();
      },
      [&]() -> int {
        const Scene scene = load_scene(scene_path);
        const api::json doc = load_document(request_path, "evaluate request");
        const EvaluateRequest request = validated("evaluate request '" + request_path + "'", [&] {
          return api::parse_evaluate_request(doc, scene);
        });
        const EvaluateResult result = evaluate(scene, request);
        // Indented like every document the CLI writes (dump(1)).
        emit_text(out, api::evaluate_result_text(result, scene, request.trace, 1));
        const std::size_t poses =
            request.use_tips ? request.tips.size() : static_cast<std::size_t>(request.steps);
        std::fprintf(stderr, "G = %.3f, G/S = %.4f over %zu poses, feasible: %s\n", result.cost,
                     result.cost_per_step, poses, result.feasible ? "yes" : "no");
        print_depths(stderr, result.max_penetration_by_object, scene);
        return 0;
      });
}

}  // namespace mirsplan::cli

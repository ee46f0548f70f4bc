// mirsplan ports: rank candidate trocar positions for a target (issue 14),
// each with its optimised path, from a scene and a port search request.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>

#include <mirsplan/port_search.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/interrupt.h"
#include "clients/cli/surface_file.h"

namespace mirsplan::cli {
namespace {

// One line a second on stderr: candidates settled, the best port so far.
class PortProgressPrinter {
 public:
  explicit PortProgressPrinter(bool enabled) : enabled_(enabled) {}
  void operator()(const PortSearchProgress& p) {
    if (!enabled_ || (p.elapsed_ms < next_ms_ && p.done < p.total)) return;
    next_ms_ = p.elapsed_ms + 1000.0;
    if (p.best_cost) {
      std::fprintf(stderr, "  %d/%d candidates, best %.6g (%s), %.1f s\n", p.done, p.total,
                   *p.best_cost, p.best_feasible ? "feasible" : "infeasible", p.elapsed_ms / 1000);
    } else {
      std::fprintf(stderr, "  %d/%d candidates, %.1f s\n", p.done, p.total, p.elapsed_ms / 1000);
    }
  }

 private:
  bool enabled_;
  double next_ms_ = 0.0;
};

}  // namespace

int run_ports(Arguments& args) {
  std::string scene_path, request_path, out;
  std::optional<std::string> surface_path;
  bool quiet = false;
  return run_command(
      "ports",
      [&] {
        scene_path = args.required("scene");
        request_path = args.required("request");
        surface_path = args.value("surface");
        out = args.value("out").value_or("");
        quiet = args.flag("quiet");
        args.finish();
      },
      [&]() -> int {
        const Scene scene = load_scene(scene_path);
        api::json doc = load_document(request_path, "port search request");
        if (surface_path) {
          // --surface supplies candidates.surface; the request's spacing, near and radius stay.
          if (!doc.is_object()) doc = api::json::object();
          api::json& candidates = doc["candidates"];
          if (!candidates.is_object()) candidates = api::json::object();
          candidates.erase("points");
          candidates.erase("normals");
          try {
            candidates["surface"] = surface_document(*surface_path);
          } catch (const std::exception& e) {
            std::fprintf(stderr, "mirsplan ports: %s\n", e.what());
            return 2;  // an input that cannot be read, as for --scene and --request
          }
        }
        const PortSearchRequest request =
            validated("port search request '" + request_path + "'",
                      [&] { return api::parse_port_search_request(doc, scene); });
        CancellationToken interrupt;
        std::optional<InterruptCancels> ctrl_c(std::in_place, interrupt);
        if (!quiet)
          std::fprintf(stderr, "port search: %zu candidates, top %d, degree %d, %d steps, %s\n",
                       request.candidates.size(), request.top, request.plan.degree,
                       request.plan.steps, request.plan.optimizer.method.c_str());
        const ThreadPool pool(hardware_threads());
        PortSearchControl control;
        control.progress = PortProgressPrinter(!quiet);
        control.cancel = &interrupt;
        control.runner = &pool;
        const PortSearchResult result = search_ports(scene, request, control);
        ctrl_c.reset();
        emit_document(out, api::port_search_result_to_json(result, request, scene));
        std::fprintf(
            stderr,
            "%s: %zu candidates: %d planned, %d pruned, %d cancelled; rejected %d by angle, %d "
            "by length, %d too close, %d by box; %.2f s\n",
            result.status == PlanStatus::cancelled ? "cancelled" : "done", result.candidates.size(),
            result.planned, result.pruned, result.cancelled, result.rejected_angle,
            result.rejected_length, result.rejected_too_close, result.rejected_box,
            result.elapsed_ms / 1000);
        for (std::size_t k = 0; k < result.top.size(); ++k) {
          const PortCandidateResult& c = result.candidates[result.top[k].candidate];
          std::fprintf(stderr, "  #%zu  entry [%.2f, %.2f, %.2f]  cost %.6g  %s\n", k + 1,
                       c.entry_point.x(), c.entry_point.y(), c.entry_point.z(), *c.cost,
                       c.feasible ? "feasible" : "infeasible");
        }
        return result.status == PlanStatus::cancelled ? 130 : 0;
      });
}

}  // namespace mirsplan::cli

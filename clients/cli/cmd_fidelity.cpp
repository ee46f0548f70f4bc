// mirsplan fidelity: the model's depths beside the probe's distance to the
// organs' true surfaces along a plan or a path (docs/fidelity.md), the same
// report as POST /v1/scenes/{id}/fidelity.
#include <cstdio>

#include <mirsplan/api/fidelity.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/plan_inputs.h"

namespace mirsplan::cli {
namespace {

struct Options {
  std::string manifest, scene, result, request, out;
  bool quiet = false;
};

api::FidelityPath read_path(const Options& o, const Scene& scene) {
  if (o.result.empty()) {
    const api::json doc = load_document(o.request, "path");
    return validated("path '" + o.request + "'",
                     [&] { return api::parse_fidelity_path(doc, scene); });
  }
  const PlanFiles files = read_plan_files("fidelity", o.result, o.request);
  const std::string request_name = o.request.empty() ? o.result : o.request;
  const PlanRequest request = validated("plan request '" + request_name + "'", [&] {
    return api::parse_plan_request(files.request, scene);
  });
  const api::PlanExport plan = validated("result '" + o.result + "'", [&] {
    return api::read_plan_export(files.name, request, files.result, scene, files.pointer);
  });
  return api::fidelity_path_of_plan(plan, request.engine);
}

void print_summary(const api::json& report) {
  std::fprintf(stderr, "%-18s %6s %8s %7s %7s %10s %10s\n", "organ", "pairs", "phantom", "missed",
               "rate", "model mm", "true mm");
  const auto row = [](const std::string& name, const api::json& c) {
    std::fprintf(stderr, "%-18s %6ld %8ld %7ld %6.2f%% %10.2f %10.2f\n", name.c_str(),
                 c["pairs"].get<long>(), c["phantom"].get<long>(), c["missed"].get<long>(),
                 100 * c["rate"].get<double>(), c["max_model_depth"].get<double>(),
                 c["max_true_depth"].get<double>());
  };
  for (const api::json& o : report["by_object"])
    if (o["pairs"].get<long>() > 0) row(o["name"].get<std::string>(), o);
  row("all", report["totals"]);
  std::fprintf(stderr, "%zu poses; pairs where the model or the surface says contact\n",
               report["poses"].get<std::size_t>());
  for (const api::json& name : report["without_source"])
    std::fprintf(stderr, "warning: %s has no source surface in the manifest: not measured\n",
                 name.get<std::string>().c_str());
}

}  // namespace

int run_fidelity(Arguments& args) {
  Options o;
  return run_command(
      "fidelity",
      [&] {
        o.manifest = args.required("manifest");
        o.scene = args.required("scene");
        o.result = args.value("result").value_or("");
        o.request = args.value("request").value_or("");
        o.out = args.value("out").value_or("");
        o.quiet = args.flag("quiet");
        args.finish();
        if (o.result.empty() && o.request.empty())
          throw UsageError("give --result (a plan) or --request (a path document)");
      },
      [&]() -> int {
        const Scene scene = load_scene(o.scene);
        const std::vector<api::SourceSurface> sources = load_sources(o.manifest);
        const api::FidelityPath path = read_path(o, scene);
        const api::SourceDistances distances(scene, sources);
        if (distances.empty()) {
          std::fprintf(stderr,
                       "mirsplan fidelity: the manifest '%s' names none of the scene's objects\n",
                       o.manifest.c_str());
          throw InputError{};
        }
        const FidelityOptions options;
        const FidelityReport report = api::measure_path_fidelity(scene, distances, path, options);
        const api::json doc = api::fidelity_report_to_json(report, scene, distances, options);
        emit_text(o.out, doc.dump(1) + "\n");
        if (!o.quiet) print_summary(doc);
        return 0;
      });
}

}  // namespace mirsplan::cli

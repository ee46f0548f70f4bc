// mirsplan export: a plan's result as a file for 3D Slicer and other tools
// (docs/export.md), the same bytes as GET /v1/plans/{id}/export.
#include <cstdio>
#include <optional>

#include <mirsplan/api/plan_export.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/plan_inputs.h"

namespace mirsplan::cli {

int run_export(Arguments& args) {
  std::string result_path, scene_path, request_path, out;
  std::optional<api::ExportFormat> format;
  return run_command(
      "export",
      [&] {
        result_path = args.required("result");
        scene_path = args.required("scene");
        const std::string name = args.required("format");
        out = args.required("out");
        request_path = args.value("request").value_or("");
        args.finish();
        format = api::parse_export_format(name);
        if (!format)
          throw UsageError("--format must be one of " + api::export_format_names() + ", got '" +
                           name + "'");
      },
      [&]() -> int {
        const Scene scene = load_scene(scene_path);
        const PlanFiles files = read_plan_files("export", result_path, request_path);
        const std::string request_name = request_path.empty() ? result_path : request_path;
        const PlanRequest request = validated("plan request '" + request_name + "'", [&] {
          return api::parse_plan_request(files.request, scene);
        });
        const api::PlanExport plan = validated("result '" + result_path + "'", [&] {
          return api::read_plan_export(files.name, request, files.result, scene, files.pointer);
        });
        const api::ExportedFile file = api::export_plan(plan, scene, *format);
        write_file_atomically(out, file.content);
        if (scene.coordinate_system().empty())
          std::fprintf(stderr,
                       "mirsplan export: the scene records no coordinate_system: its coordinates "
                       "are written unchanged%s\n",
                       *format == api::ExportFormat::slicer ? " and labelled LPS" : "");
        std::fprintf(stderr, "exported %s (%s, %zu bytes) to %s\n", plan.name.c_str(),
                     api::export_format_name(*format), file.content.size(), out.c_str());
        return 0;
      });
}

}  // namespace mirsplan::cli

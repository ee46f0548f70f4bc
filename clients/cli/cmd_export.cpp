// mirsplan export: a plan's result as a file for 3D Slicer and other tools
// (docs/export.md), the same bytes as GET /v1/plans/{id}/export.
#include <cstdio>
#include <optional>

#include <mirsplan/api/plan_export.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

// Reported, then exit 2 (as an invalid document is).
[[noreturn]] void refuse(const std::string& message) {
  std::fprintf(stderr, "mirsplan export: %s\n", message.c_str());
  throw InputError{};
}

// The file's name without its folder and ".json": names the markups.
std::string stem_of(const std::string& path) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  const std::size_t json = stem.rfind(".json");
  return json != std::string::npos && json + 5 == stem.size() ? stem.substr(0, json) : stem;
}

struct PlanFiles {
  std::string name;
  api::json request, result;
  std::string pointer;  // of the result in its file
};

// --result is `mirsplan plan`'s result, with --request the plan request it
// ran; or a plan as GET /v1/plans/{id} gives it, which holds both.
PlanFiles read_plan_files(const std::string& result_path, const std::string& request_path) {
  const api::json doc = load_document(result_path, "result");
  if (doc.is_object() && doc.contains("request") && doc.contains("result")) {
    if (doc["result"].is_null())
      refuse("the plan in '" + result_path + "' has no result (status " +
             doc.value("status", api::json("unknown")).dump() + "): nothing to export");
    const auto id = doc.find("id");
    return {id != doc.end() && id->is_string() ? id->get<std::string>() : stem_of(result_path),
            doc["request"], doc["result"], "/result"};
  }
  if (request_path.empty())
    refuse("--request is required: '" + result_path +
           "' is a result document, which does not say where the entry point was or which probe "
           "ran (give the plan request it came from, or the plan as GET /v1/plans/{id} gives it)");
  return {stem_of(result_path), load_document(request_path, "plan request"), doc, ""};
}

}  // namespace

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
        const PlanFiles files = read_plan_files(result_path, request_path);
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

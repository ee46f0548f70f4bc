// mirsplan scene-import: organ meshes and CT labelmaps named by a manifest
// become a scene document (convex parts in LPS millimetres) and a report.
#include <cstdio>
#include <exception>

#include <mirsplan/api/scene_import.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/plan_inputs.h"

namespace mirsplan::cli {
namespace {

void print_progress(std::size_t done, std::size_t total, const api::json& r) {
  std::fprintf(stderr,
               "[%zu/%zu] %-24s %3d parts  excess %6.1f %%  coverage %.4f  %6d points  %.2f s\n",
               done, total, r["name"].get<std::string>().c_str(), r["parts"].get<int>(),
               100.0 * r["excess"].get<double>(), r["coverage"].get<double>(),
               r["points"].get<int>(), r["seconds"].get<double>());
}

}  // namespace

int run_scene_import(Arguments& args) {
  std::string manifest_path, scene_out, report_out;
  bool quiet = false;
  return run_command(
      "scene-import",
      [&] {
        manifest_path = args.required("manifest");
        scene_out = args.value("scene-out").value_or("");
        report_out = args.value("report").value_or("");
        quiet = args.flag("quiet");
        args.finish();
      },
      [&]() -> int {
        const std::string what = "import manifest '" + manifest_path + "'";
        const api::ImportManifest manifest = load_manifest(manifest_path);
        const api::ImportFiles files = read_manifest_files(manifest, manifest_path);
        const ThreadPool pool(hardware_threads());
        api::ImportProgress progress;
        if (!quiet) progress = print_progress;
        const api::SceneImport imported =
            validated(what, [&] { return api::import_scene(manifest, files, &pool, progress); });
        // What `plan` and POST /v1/scenes will do with it, before anything is written.
        validated("imported scene", [&] { return api::build_scene(imported.scene); });
        // Serialise both before writing either, so a failure leaves no half pair.
        const std::string scene_text = api::scene_to_json(imported.scene).dump();
        const std::string report_text = imported.report.dump(2) + "\n";
        if (!report_out.empty()) write_file_atomically(report_out, report_text);
        emit_text(scene_out, scene_text);
        if (!quiet) {
          for (const auto& warning : imported.report["warnings"])
            std::fprintf(stderr, "warning: %s\n", warning.get<std::string>().c_str());
          std::fprintf(stderr, "imported %zu objects, %d parts, %d points in %.2f s\n",
                       imported.scene.objects.size(), imported.report["parts"].get<int>(),
                       imported.report["points"].get<int>(),
                       imported.report["seconds"].get<double>());
        }
        return 0;
      });
}

}  // namespace mirsplan::cli

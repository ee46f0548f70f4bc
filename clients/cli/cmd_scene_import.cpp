// mirsplan scene-import: organ meshes and CT labelmaps named by a manifest
// become a scene document (convex parts in LPS millimetres) and a report.
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include <mirsplan/api/scene_import.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// The files the manifest names, read from beside it; a missing one is an
// error at the field that names it.
api::ImportFiles read_named_files(const api::ImportManifest& manifest, const std::string& folder) {
  api::ImportFiles files;
  std::vector<api::FieldError> errors;
  for (const api::ManifestFile& f : api::manifest_files(manifest)) {
    std::ifstream in(folder + f.path, std::ios::binary);
    std::ostringstream bytes;
    if (in) bytes << in.rdbuf();
    if (!in || in.bad())
      errors.push_back({f.pointer, f.path + ": cannot read '" + folder + f.path + "'"});
    else
      files.emplace(f.path, bytes.str());
  }
  if (!errors.empty()) throw api::ValidationError(errors);
  return files;
}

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
        const api::json doc = load_document(manifest_path, "import manifest");
        const std::string what = "import manifest '" + manifest_path + "'";
        const api::ImportManifest manifest =
            validated(what, [&] { return api::parse_import_manifest(doc); });
        const api::ImportFiles files =
            validated(what, [&] { return read_named_files(manifest, folder_of(manifest_path)); });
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

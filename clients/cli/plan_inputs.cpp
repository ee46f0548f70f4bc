#include "clients/cli/plan_inputs.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

// Reported, then exit 2 (as an invalid document is).
[[noreturn]] void refuse(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "mirsplan %s: %s\n", command.c_str(), message.c_str());
  throw InputError{};
}

// The file's name without its folder and ".json": names the markups.
std::string stem_of(const std::string& path) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  const std::size_t json = stem.rfind(".json");
  return json != std::string::npos && json + 5 == stem.size() ? stem.substr(0, json) : stem;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

api::ImportManifest load_manifest(const std::string& path) {
  const api::json doc = load_document(path, "import manifest");
  return validated("import manifest '" + path + "'",
                   [&] { return api::parse_import_manifest(doc); });
}

api::ImportFiles read_manifest_files(const api::ImportManifest& manifest,
                                     const std::string& manifest_path) {
  const std::string folder = folder_of(manifest_path);
  return validated("import manifest '" + manifest_path + "'", [&] {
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
  });
}

std::vector<api::SourceSurface> load_sources(const std::string& manifest_path) {
  const api::ImportManifest manifest = load_manifest(manifest_path);
  const api::ImportFiles files = read_manifest_files(manifest, manifest_path);
  return validated("import manifest '" + manifest_path + "'",
                   [&] { return api::import_sources(manifest, files); });
}

PlanFiles read_plan_files(const std::string& command, const std::string& result_path,
                          const std::string& request_path) {
  const api::json doc = load_document(result_path, "result");
  if (doc.is_object() && doc.contains("request") && doc.contains("result")) {
    if (doc["result"].is_null())
      refuse(command, "the plan in '" + result_path + "' has no result (status " +
                          doc.value("status", api::json("unknown")).dump() + "): nothing to " +
                          command);
    const auto id = doc.find("id");
    return {id != doc.end() && id->is_string() ? id->get<std::string>() : stem_of(result_path),
            doc["request"], doc["result"], "/result"};
  }
  if (request_path.empty())
    refuse(command,
           "--request is required: '" + result_path +
               "' is a result document, which does not say where the entry point was or which "
               "probe ran (give the plan request it came from, or the plan as GET "
               "/v1/plans/{id} gives it)");
  return {stem_of(result_path), load_document(request_path, "plan request"), doc, ""};
}

}  // namespace mirsplan::cli

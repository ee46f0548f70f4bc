#include "clients/cli/inputs.h"

#include <cctype>

#include <mirsplan/synthetic_scene.h>

#include "clients/cli/files.h"

namespace mirsplan::cli {

void report(const std::string& what, const api::ValidationError& e) {
  print_validation_errors(what, e);
}

api::json load_document(const std::string& path, const std::string& what) {
  return validated(what + " '" + path + "'", [&] { return read_json_file(path); });
}

Scene load_scene(const std::string& path) {
  const api::json doc = load_document(path, "scene");
  return validated("scene '" + path + "'",
                   [&] { return api::build_scene(api::parse_scene(doc), &doc); });
}

Workload example_workload() {
  SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  Scene scene = Scene::build(abdomen.scene);
  return {"synthetic abdomen (scene-gen --seed 1)", "example", std::move(abdomen.scene),
          std::move(scene), abdomen.request};
}

Workload load_workload(const std::string& scene_path, const std::string& request_path) {
  const api::json scene_doc = load_document(scene_path, "scene");
  const std::string what = "scene '" + scene_path + "'";
  SceneSpec spec = validated(what, [&] { return api::parse_scene(scene_doc); });
  Scene scene = validated(what, [&] { return api::build_scene(spec, &scene_doc); });
  const api::json doc = load_document(request_path, "plan request");
  PlanRequest request = validated("plan request '" + request_path + "'",
                                  [&] { return api::parse_plan_request(doc, scene); });
  std::string stem = request_path.substr(request_path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.rfind(".json"));
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  std::string key = spec.name + "--" + stem;
  return {scene_path + " + " + request_path, std::move(key), std::move(spec), std::move(scene),
          std::move(request)};
}

}  // namespace mirsplan::cli

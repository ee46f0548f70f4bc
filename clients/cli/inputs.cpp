#include "clients/cli/inputs.h"

#include "clients/cli/files.h"
#include "core/synthetic_scene.h"

namespace mirsplan::cli {

void report(const std::string& what, const api::ValidationError& e) {
  print_validation_errors(what, e);
}

api::json load_document(const std::string& path, const std::string& what) {
  return validated(what + " '" + path + "'", [&] { return read_json_file(path); });
}

Scene load_scene(const std::string& path) {
  const api::json doc = load_document(path, "scene");
  return validated("scene '" + path + "'", [&] { return api::build_scene(api::parse_scene(doc), &doc); });
}

Workload example_workload() {
  SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  Scene scene = Scene::build(abdomen.scene);
  return {"synthetic abdomen (scene-gen --seed 1)", std::move(abdomen.scene), std::move(scene), abdomen.request};
}

Workload load_workload(const std::string& scene_path, const std::string& request_path) {
  const api::json scene_doc = load_document(scene_path, "scene");
  const std::string what = "scene '" + scene_path + "'";
  SceneSpec spec = validated(what, [&] { return api::parse_scene(scene_doc); });
  Scene scene = validated(what, [&] { return api::build_scene(spec, &scene_doc); });
  const api::json doc = load_document(request_path, "plan request");
  PlanRequest request =
      validated("plan request '" + request_path + "'", [&] { return api::parse_plan_request(doc, scene); });
  return {scene_path + " + " + request_path, std::move(spec), std::move(scene), std::move(request)};
}

}  // namespace mirsplan::cli

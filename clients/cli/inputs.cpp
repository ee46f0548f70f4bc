#include "clients/cli/inputs.h"

#include <cctype>

#include <mirsplan/synthetic_scene.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/files.h"

namespace mirsplan::cli {

void report(const std::string& what, const api::ValidationError& e) {
  print_validation_errors(what, e);
}

api::json load_document(const std::string& path, const std::string& what) {
  return validated(what + " '" + path + "'", [&] { return read_json_file(path); });
}

namespace {

// The scene's text read without a JSON tree when it is valid (a million
// points take a second less so) and its hulls built on a pool of its own.
SceneSpec read_scene(const std::string& path, std::string* text) {
  const std::string what = "scene '" + path + "'";
  *text = validated(what, [&] { return read_text_file(path); });
  return validated(what, [&] { return api::parse_scene_text(*text); });
}

Scene build(const std::string& path, const SceneSpec& spec, const std::string& text) {
  const ThreadPool pool(hardware_threads());
  return validated("scene '" + path + "'",
                   [&] { return api::build_scene_from_text(spec, text, &pool); });
}

}  // namespace

Scene load_scene(const std::string& path) {
  std::string text;
  const SceneSpec spec = read_scene(path, &text);
  return build(path, spec, text);
}

Workload example_workload() {
  SyntheticAbdomen abdomen = make_synthetic_abdomen({});
  Scene scene = Scene::build(abdomen.scene);
  return {"synthetic abdomen (scene-gen --seed 1)", "example", std::move(abdomen.scene),
          std::move(scene), abdomen.request};
}

Workload load_workload(const std::string& scene_path, const std::string& request_path) {
  std::string scene_text;
  SceneSpec spec = read_scene(scene_path, &scene_text);
  Scene scene = build(scene_path, spec, scene_text);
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

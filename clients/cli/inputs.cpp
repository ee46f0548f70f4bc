#include "clients/cli/inputs.h"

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
  return validated("scene '" + path + "'", [&] { return api::build_scene(api::parse_scene(doc), &doc); });
}

}  // namespace mirsplan::cli

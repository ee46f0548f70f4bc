#include "documents/scene_coordinate_system.h"

#include "json/json_reader.h"

namespace mirsplan::api {

bool is_scene_coordinate_system(std::string_view code) { return code == "LPS" || code == "RAS"; }

std::string read_scene_coordinate_system(const nlohmann::json& value, ErrorList& errors) {
  const std::optional<std::string> code = read_string(value, "/coordinate_system", errors);
  if (!code) return "";
  if (!is_scene_coordinate_system(*code)) {
    errors.add("/coordinate_system",
               "\"" + *code +
                   "\" is not a scene coordinate system: \"LPS\" or \"RAS\", the patient frame "
                   "of the scene's coordinates (leave it out when it is not known)");
    return "";
  }
  return *code;
}

}  // namespace mirsplan::api

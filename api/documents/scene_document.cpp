// The scene document: organs as named objects with stiffness and point-cloud parts.
#include <string>
#include <unordered_map>

#include <mirsplan/api/documents.h>

#include "documents/scene_coordinate_system.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"
#include "json/json_writer.h"

namespace mirsplan::api {

namespace {

constexpr std::size_t kMinPartPoints = 4;  // fewer cannot span a volume

PartSpec parse_points(const json& value, const std::string& pointer, ErrorList& errors) {
  PartSpec part;
  if (!read_array(value, pointer, errors)) return part;
  if (value.size() < kMinPartPoints) {
    errors.add(pointer, std::to_string(value.size()) + (value.size() == 1 ? " point" : " points") +
                            ", a part needs at least " + std::to_string(kMinPartPoints));
  }
  part.points.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    // The pointer string is built only for a bad point: clouds run to 100,000s.
    if (std::optional<Vec3> p = vec3_value(value[i])) {
      part.points.push_back(*p);
    } else {
      read_vec3(value[i], child_pointer(pointer, i), errors);
    }
  }
  return part;
}

void parse_parts(const json& value, const std::string& pointer, ErrorList& errors,
                 ObjectSpec* object) {
  if (!read_array(value, pointer, errors)) return;
  if (value.empty()) errors.add(pointer, "at least one part is required");
  for (std::size_t j = 0; j < value.size(); ++j) {
    ObjectReader part(value[j], child_pointer(pointer, j), errors, {"points"});
    if (const json* points = part.require("points")) {
      object->parts.push_back(parse_points(*points, part.pointer_to("points"), errors));
    }
  }
}

// `first_index` maps each name seen so far to the object that has it.
ObjectSpec parse_object(const json& value, std::size_t index, ErrorList& errors,
                        std::unordered_map<std::string, std::size_t>* first_index) {
  ObjectReader reader(value, child_pointer("/objects", index), errors,
                      {"name", "stiffness", "max_penetration", "parts", "points"});
  ObjectSpec object;
  if (const json* name = reader.require("name")) {
    if (std::optional<std::string> n = read_name(*name, reader.pointer_to("name"), errors)) {
      const auto [it, inserted] = first_index->emplace(*n, index);
      if (!inserted) {
        errors.add(
            reader.pointer_to("name"),
            "duplicate name \"" + *n + "\", already used by object " + std::to_string(it->second));
      }
      object.name = *n;
    }
  }
  if (const json* stiffness = reader.require("stiffness")) {
    // e_o > 0: a zero weight would hide the organ from the cost (eq. 3).
    if (auto e =
            read_number(*stiffness, reader.pointer_to("stiffness"), errors, greater_than(0.0))) {
      object.stiffness = *e;
    }
  }
  if (const json* max_penetration = reader.get("max_penetration")) {
    object.max_penetration =
        read_number(*max_penetration, reader.pointer_to("max_penetration"), errors, at_least(0.0));
  }
  const json* parts = reader.get("parts");
  const json* points = reader.get("points");
  if (parts && points) {
    errors.add(reader.pointer_to("points"),
               "an object has either \"parts\" or \"points\" (shorthand for one part), not both");
  } else if (parts) {
    parse_parts(*parts, reader.pointer_to("parts"), errors, &object);
  } else if (points) {
    object.parts.push_back(parse_points(*points, reader.pointer_to("points"), errors));
  } else if (reader.valid()) {
    errors.add(reader.pointer(), "needs \"parts\" or \"points\"");
  }
  return object;
}

// True when object `index` of the document gave its points in the shorthand form.
bool uses_shorthand(const json* doc, std::size_t index) {
  if (doc == nullptr || !doc->is_object()) return false;
  const auto objects = doc->find("objects");
  if (objects == doc->end() || !objects->is_array() || index >= objects->size()) return false;
  const json& object = (*objects)[index];
  return object.is_object() && object.contains("points");
}

}  // namespace

SceneSpec parse_scene(const json& doc) {
  ErrorList errors;
  ObjectReader reader(doc, "", errors, {"name", "coordinate_system", "objects"});
  SceneSpec spec;
  if (const json* name = reader.get("name")) {
    if (std::optional<std::string> n = read_name(*name, reader.pointer_to("name"), errors))
      spec.name = *n;
  }
  if (const json* frame = reader.get("coordinate_system"))
    spec.coordinate_system = read_scene_coordinate_system(*frame, errors);
  if (const json* objects = reader.require("objects")) {
    if (read_array(*objects, "/objects", errors)) {
      if (objects->empty()) errors.add("/objects", "at least one object is required");
      std::unordered_map<std::string, std::size_t> first_index;
      spec.objects.reserve(objects->size());
      for (std::size_t i = 0; i < objects->size(); ++i) {
        spec.objects.push_back(parse_object((*objects)[i], i, errors, &first_index));
      }
    }
  }
  errors.throw_if_any();
  return spec;
}

namespace {

// Where a SceneError is, in the form the document used (doc may be null).
std::string scene_error_pointer(const SceneError& e, const json* doc) {
  std::string pointer = "/objects";
  if (e.object_index() >= 0) {
    const auto i = static_cast<std::size_t>(e.object_index());
    pointer = child_pointer(pointer, i);
    if (e.part_index() >= 0) {
      pointer = uses_shorthand(doc, i)
                    ? child_pointer(pointer, "points")
                    : child_pointer(child_pointer(child_pointer(pointer, "parts"),
                                                  static_cast<std::size_t>(e.part_index())),
                                    "points");
    }
  }
  return pointer;
}

}  // namespace

Scene build_scene(const SceneSpec& spec, const json* doc, const TaskRunner* runner) {
  try {
    return Scene::build(spec, runner);
  } catch (const SceneError& e) {
    throw ValidationError({{scene_error_pointer(e, doc), e.detail()}});
  }
}

SceneSpec parse_scene_text(const std::string& text) {
  if (std::optional<SceneSpec> spec = read_valid_scene_text(text)) return std::move(*spec);
  return parse_scene(parse_json_text(text));
}

Scene build_scene_from_text(const SceneSpec& spec, const std::string& text,
                            const TaskRunner* runner) {
  try {
    return Scene::build(spec, runner);
  } catch (const SceneError& e) {
    const json doc = parse_json_text(text);
    throw ValidationError({{scene_error_pointer(e, &doc), e.detail()}});
  }
}

json scene_to_json(const SceneSpec& spec) {
  json doc = json::object();
  if (!spec.name.empty()) doc["name"] = spec.name;
  if (!spec.coordinate_system.empty()) doc["coordinate_system"] = spec.coordinate_system;
  json objects = json::array();
  for (const ObjectSpec& object : spec.objects) {
    json o = {{"name", object.name}, {"stiffness", object.stiffness}};
    if (object.max_penetration) o["max_penetration"] = *object.max_penetration;
    json parts = json::array();
    for (const PartSpec& part : object.parts)
      parts.push_back({{"points", vec3_list_to_json(part.points)}});
    o["parts"] = std::move(parts);
    objects.push_back(std::move(o));
  }
  doc["objects"] = std::move(objects);
  return doc;
}

}  // namespace mirsplan::api

// The import manifest: which files hold which organ, in what frame and units,
// and how finely to decompose.
#include <set>
#include <unordered_map>

#include <mirsplan/api/scene_import.h>

#include "import/organ_presets.h"
#include "import/patient_frame.h"
#include "import/totalsegmentator_labels.h"
#include "json/json_pointer.h"
#include "json/json_reader.h"

namespace mirsplan::api {
namespace {

constexpr int kMaxParts = 1024;
constexpr int kMaxSurfacePoints = 1000000;
constexpr double kMaxResolution = 100.0;      // mm
constexpr double kMaxSegmentLength = 1000.0;  // mm

// A relative path, '/'-separated, printable ASCII. The CLI reads it from the
// manifest's folder; the server only matches it against the uploaded parts'
// file names and never touches its file system with it.
bool safe_relative_path(const std::string& path) {
  if (path.empty() || path.size() > 255 || path.front() == '/') return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end == start) return false;  // "a//b" or a trailing "/"
    start = end + 1;
  }
  for (char c : path)
    if (c < 0x20 || c > 0x7e || c == '\\') return false;
  return true;
}

void read_decomposition(const json& value, const std::string& pointer, ErrorList& errors,
                        DecompositionOptions* options) {
  ObjectReader reader(
      value, pointer, errors,
      {"max_parts", "max_excess", "surface_points", "resolution", "segment_length"});
  if (const json* v = reader.get("max_parts"))
    if (auto n = read_integer(*v, reader.pointer_to("max_parts"), errors, 1, kMaxParts))
      options->max_parts = static_cast<int>(*n);
  if (const json* v = reader.get("max_excess"))
    if (auto x = read_number(*v, reader.pointer_to("max_excess"), errors, at_least(0.0)))
      options->max_excess = *x;
  if (const json* v = reader.get("surface_points"))
    if (auto n =
            read_integer(*v, reader.pointer_to("surface_points"), errors, 8, kMaxSurfacePoints))
      options->surface_points = static_cast<int>(*n);
  if (const json* v = reader.get("resolution")) {
    NumberLimits limits = greater_than(0.0);
    limits.max = kMaxResolution;
    if (auto x = read_number(*v, reader.pointer_to("resolution"), errors, limits))
      options->resolution = *x;
  }
  if (const json* v = reader.get("segment_length")) {
    NumberLimits limits = greater_than(0.0);
    limits.max = kMaxSegmentLength;
    if (auto x = read_number(*v, reader.pointer_to("segment_length"), errors, limits))
      options->segment_length = *x;
  }
}

void read_label(const json& value, const std::string& pointer, ErrorList& errors,
                ImportObject* object) {
  if (value.is_string()) {
    const std::string name = value.get<std::string>();
    if (const auto label = totalsegmentator_label(name)) {
      object->label = *label;
      object->label_name = name;
    } else {
      errors.add(pointer, "\"" + name + "\" is not a TotalSegmentator label name (known: " +
                              totalsegmentator_label_list() + "); give the number instead");
    }
    return;
  }
  if (auto n = read_integer(value, pointer, errors, 1, 2147483647LL))
    object->label = static_cast<int>(*n);
}

ImportObject read_object(const json& value, const std::string& pointer, ErrorList& errors,
                         const DecompositionOptions& defaults,
                         std::unordered_map<std::string, std::size_t>* first_index,
                         std::size_t index) {
  ObjectReader reader(value, pointer, errors,
                      {"name", "mesh", "labelmap", "label", "shape", "stiffness", "max_penetration",
                       "decomposition"});
  ImportObject object;
  object.decomposition = defaults;
  if (const json* name = reader.require("name")) {
    if (auto n = read_name(*name, reader.pointer_to("name"), errors)) {
      const auto [it, inserted] = first_index->emplace(*n, index);
      if (!inserted)
        errors.add(
            reader.pointer_to("name"),
            "duplicate name \"" + *n + "\", already used by object " + std::to_string(it->second));
      object.name = *n;
    }
  }
  const json* mesh = reader.get("mesh");
  const json* labelmap = reader.get("labelmap");
  if (mesh && labelmap) {
    errors.add(reader.pointer_to("labelmap"),
               "an object has either \"mesh\" or \"labelmap\", not both");
  } else if (!mesh && !labelmap) {
    if (reader.valid())
      errors.add(pointer, "needs \"mesh\" (a surface file) or \"labelmap\" (a NIfTI file)");
  } else {
    object.file_field = mesh ? "mesh" : "labelmap";
    const std::string file_pointer = reader.pointer_to(object.file_field);
    if (auto path = read_string(*(mesh ? mesh : labelmap), file_pointer, errors)) {
      if (safe_relative_path(*path))
        object.file = *path;
      else
        errors.add(file_pointer, "\"" + *path +
                                     "\" is not a relative file path ('/'-separated, no "
                                     "leading '/', printable ASCII)");
    }
  }
  const json* label = reader.get("label");
  if (labelmap && !label) errors.add(pointer, "a labelmap object needs \"label\"");
  if (mesh && label) errors.add(reader.pointer_to("label"), "\"label\" is for labelmap objects");
  if (labelmap && label) read_label(*label, reader.pointer_to("label"), errors, &object);

  if (const json* v = reader.get("shape"))
    if (auto s = read_choice(*v, reader.pointer_to("shape"), errors, {"solid", "tube"}, "shape"))
      object.shape = *s == "tube" ? OrganShape::tube : OrganShape::solid;
  if (const json* v = reader.get("stiffness"))
    object.stiffness = read_number(*v, reader.pointer_to("stiffness"), errors, greater_than(0.0));
  if (const json* v = reader.get("max_penetration")) {
    object.max_penetration =
        read_number(*v, reader.pointer_to("max_penetration"), errors, at_least(0.0));
    object.max_penetration_given = true;
  }
  if (!reader.get("stiffness") && reader.valid()) {
    const std::string organ = object.label_name.value_or(object.name);
    if (!organ_preset(organ))
      errors.add(reader.pointer_to("stiffness"), "required: no preset covers \"" + organ +
                                                     "\" (see docs/import.md, Organ presets)");
  }
  if (const json* v = reader.get("decomposition"))
    read_decomposition(*v, reader.pointer_to("decomposition"), errors, &object.decomposition);
  return object;
}

}  // namespace

ImportManifest parse_import_manifest(const json& doc) {
  ErrorList errors;
  ObjectReader reader(doc, "", errors,
                      {"name", "coordinate_system", "units", "objects", "decomposition"});
  ImportManifest manifest;
  if (const json* v = reader.get("name"))
    if (auto n = read_name(*v, "/name", errors)) manifest.name = *n;
  if (const json* v = reader.get("coordinate_system")) {
    if (auto code = read_string(*v, "/coordinate_system", errors)) {
      if (to_lps(*code))
        manifest.coordinate_system = *code;
      else
        errors.add("/coordinate_system",
                   "\"" + *code +
                       "\" is not a patient frame: three letters, one of L/R, one of P/A and one "
                       "of S/I, such as \"LPS\" or \"RAS\"");
    }
  }
  if (const json* v = reader.get("units"))
    if (auto u = read_choice(*v, "/units", errors, {"mm", "cm", "m"}, "unit")) manifest.units = *u;
  DecompositionOptions defaults;
  if (const json* v = reader.get("decomposition"))
    read_decomposition(*v, "/decomposition", errors, &defaults);
  if (const json* objects = reader.require("objects")) {
    if (read_array(*objects, "/objects", errors)) {
      if (objects->empty()) errors.add("/objects", "at least one object is required");
      std::unordered_map<std::string, std::size_t> first_index;
      std::unordered_map<std::string, std::string> file_field;  // a file is a mesh or a labelmap
      for (std::size_t i = 0; i < objects->size(); ++i) {
        const std::string pointer = child_pointer("/objects", i);
        manifest.objects.push_back(
            read_object((*objects)[i], pointer, errors, defaults, &first_index, i));
        const ImportObject& o = manifest.objects.back();
        if (o.file.empty()) continue;
        const auto [it, inserted] = file_field.emplace(o.file, o.file_field);
        if (!inserted && it->second != o.file_field)
          errors.add(child_pointer(pointer, o.file_field),
                     "\"" + o.file + "\" is named as a " + it->second + " by another object");
      }
    }
  }
  errors.throw_if_any();
  return manifest;
}

std::vector<ManifestFile> manifest_files(const ImportManifest& manifest) {
  std::vector<ManifestFile> files;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < manifest.objects.size(); ++i) {
    const ImportObject& o = manifest.objects[i];
    if (seen.insert(o.file).second)
      files.push_back(
          {o.file, child_pointer(child_pointer("/objects", i), o.file_field), o.file_field});
  }
  return files;
}

}  // namespace mirsplan::api

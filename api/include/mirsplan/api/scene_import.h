// Importing real anatomy: a manifest names organ meshes (STL, OBJ, PLY) and
// CT labelmaps (NIfTI) with their stiffness; each organ is decomposed into
// convex parts and the result is a scene document that `mirsplan plan` and
// POST /v1/scenes take as it is, in LPS millimetres. The CLI (files on disk)
// and the server (a multipart upload) both call this with the files' bytes.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/api/errors.h>
#include <mirsplan/decomposition.h>
#include <mirsplan/mesh.h>
#include <mirsplan/scene.h>
#include <mirsplan/task_runner.h>

namespace mirsplan::api {

struct ImportObject {
  std::string name;
  std::string file;                       // the path the manifest names
  std::string file_field;                 // "mesh" or "labelmap"
  std::optional<int> label;               // labelmap objects
  std::optional<std::string> label_name;  // when given by its TotalSegmentator name
  // Absent: a tube if the organ's name is a tube's (import/organ_presets.cpp)
  // or its surface is slender (kTubeSlenderness), else solid.
  std::optional<OrganShape> shape;
  std::optional<double> stiffness;        // absent: from the preset table
  std::optional<double> max_penetration;  // absent: from the preset table, if it has one
  bool max_penetration_given = false;
  DecompositionOptions decomposition;
};

struct ImportManifest {
  std::string name;
  std::string coordinate_system = "LPS";  // of mesh files: a three-letter code such as LPS, RAS
  std::string units = "mm";               // of mesh files: mm, cm or m
  std::vector<ImportObject> objects;
};

// Validates the manifest (every error at its JSON pointer, ValidationError).
ImportManifest parse_import_manifest(const nlohmann::json& doc);

struct ManifestFile {
  std::string path;     // as the manifest names it
  std::string pointer;  // of its first mention, e.g. /objects/0/mesh
  std::string field;    // "mesh" or "labelmap"
};
// Every file the manifest names, once, in the order of first mention.
std::vector<ManifestFile> manifest_files(const ImportManifest& manifest);

// Contents by the path the manifest names.
using ImportFiles = std::map<std::string, std::string>;

// An organ's surface as the import read it (outward, LPS mm): the truth the
// fidelity report measures the model against (fidelity.h).
struct SourceSurface {
  std::string name;  // the object's
  TriangleMesh mesh;
};

struct SceneImport {
  SceneSpec scene;
  nlohmann::json report;               // per object: parts, points, excess, coverage, time, sources
  std::vector<SourceSurface> sources;  // one per object, in the scene's order
};

// Called after each object with its entry of the report (objects finish in
// any order when the runner is parallel; calls are serialised).
using ImportProgress =
    std::function<void(std::size_t done, std::size_t total, const nlohmann::json& object_report)>;

// Reads, converts and decomposes every object. A file that is missing from
// `files` or unreadable, a label absent from its labelmap, a surface with no
// volume, an organ smaller than 1 mm or larger than 1 m: ValidationError at
// the object's pointer, the message starting with the file's name. Nothing
// is returned then. `runner` decomposes objects in parallel.
SceneImport import_scene(const ImportManifest& manifest, const ImportFiles& files,
                         const TaskRunner* runner = nullptr, const ImportProgress& progress = {});

// Only the surfaces, read and checked as import_scene reads them (no
// decomposition): what `mirsplan fidelity` holds a scene against.
std::vector<SourceSurface> import_sources(const ImportManifest& manifest, const ImportFiles& files);

}  // namespace mirsplan::api

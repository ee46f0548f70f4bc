// Running an import: files -> LPS-millimetre surfaces -> convex parts -> scene.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

#include <mirsplan/anatomy_files.h>
#include <mirsplan/api/scene_import.h>

#include "import/organ_presets.h"
#include "import/patient_frame.h"
#include "json/error_list.h"

namespace mirsplan::api {
namespace {

using json = nlohmann::json;

constexpr double kMinOrganSize = 1.0;     // mm: smaller is a unit mistake
constexpr double kMaxOrganSize = 1000.0;  // mm: no organ is a metre across

double unit_scale(const std::string& units) {
  return units == "m" ? 1000.0 : units == "cm" ? 10.0 : 1.0;
}

bool ends_with(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  return std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

// A surface file's or labelmap's content, read once however many objects use it.
struct LoadedFile {
  std::optional<MeshFile> mesh;
  std::optional<LabelmapFile> labelmap;
};

// One object's surface in LPS millimetres, with what the report says about how.
struct Surface {
  TriangleMesh mesh;
  json report;
};

void transform(TriangleMesh& mesh, const Eigen::Matrix3d& m) {
  for (Vec3& v : mesh.vertices) v = m * v;
  if (m.determinant() < 0) flip_orientation(mesh);
}

std::string present_labels(const Labelmap& map) {
  std::set<std::int32_t> labels(map.labels.begin(), map.labels.end());
  labels.erase(0);
  std::ostringstream out;
  int shown = 0;
  for (std::int32_t l : labels) {
    if (shown++ == 20) {
      out << ", ...";
      break;
    }
    out << (shown > 1 ? ", " : "") << l;
  }
  return labels.empty() ? "none" : out.str();
}

Surface surface_of(const ImportManifest& manifest, const ImportObject& object,
                   const LoadedFile& file, std::vector<std::string>& warnings) {
  Surface s;
  if (file.mesh) {
    std::string frame = manifest.coordinate_system;
    s.report["format"] = *mesh_format_of(object.file) == MeshFormat::stl   ? "stl"
                         : *mesh_format_of(object.file) == MeshFormat::obj ? "obj"
                                                                           : "ply";
    s.report["coordinate_system_from"] = "manifest";
    if (file.mesh->space) {
      s.report["coordinate_system_from"] = "file";
      if (*file.mesh->space != frame)
        warnings.push_back(object.file + ": its SPACE=" + *file.mesh->space +
                           " note wins over the manifest's coordinate_system " + frame);
      frame = *file.mesh->space;
    }
    s.report["coordinate_system"] = frame;
    s.mesh = file.mesh->mesh;
    transform(s.mesh, *to_lps(frame) * unit_scale(manifest.units));
    return s;
  }
  const LabelmapFile& nifti = *file.labelmap;
  s.report["format"] = nifti.nifti_version == 2 ? "nifti2" : "nifti1";
  s.report["coordinate_system"] = "RAS";
  s.report["coordinate_system_from"] = "file";
  s.report["transform"] = nifti.sform_code > 0 ? "sform" : "qform";
  s.report["label"] = *object.label;
  if (object.label_name) s.report["label_name"] = *object.label_name;
  s.report["voxels"] = label_voxel_count(nifti.labelmap, *object.label);
  s.mesh = label_surface(nifti.labelmap, *object.label);
  // NIfTI's world frame is RAS (its standard, for every qform/sform code).
  transform(s.mesh, *to_lps("RAS"));
  return s;
}

// Every file the manifest names is given, and only those: a missing file is
// an error at its first mention, an extra one at the whole manifest.
void check_given_files(const std::vector<ManifestFile>& named, const ImportFiles& files,
                       ErrorList& errors) {
  std::set<std::string> named_paths;
  for (const ManifestFile& f : named) {
    named_paths.insert(f.path);
    if (!files.count(f.path))
      errors.add(f.pointer, f.path + ": the manifest names this file but it was not given");
  }
  for (const auto& [path, bytes] : files)
    if (!named_paths.count(path))
      errors.add("", path + ": this file was given but the manifest does not name it");
}

// One file's content, read by its field (mesh or labelmap) and its suffix.
// Throws AnatomyFileError.
LoadedFile load_file(const ManifestFile& f, const std::string& bytes,
                     std::vector<std::string>& warnings) {
  LoadedFile file;
  if (f.field == "labelmap") {
    if (!ends_with(f.path, ".nii") && !ends_with(f.path, ".nii.gz"))
      throw AnatomyFileError("unknown labelmap format: expected a NIfTI file, .nii or .nii.gz");
    file.labelmap = read_nifti(bytes);
    if (file.labelmap->form_disagreement_voxels && *file.labelmap->form_disagreement_voxels > 0.5)
      warnings.push_back(f.path + ": its sform and qform disagree by " +
                         std::to_string(*file.labelmap->form_disagreement_voxels) +
                         " voxels; the sform was used");
    return file;
  }
  const auto format = mesh_format_of(f.path);
  if (!format) throw AnatomyFileError("unknown mesh format: expected .stl, .obj or .ply");
  file.mesh = read_mesh(bytes, *format);
  return file;
}

// Reads every file once, however many objects use it; a bad file is an error
// at its first mention.
std::map<std::string, LoadedFile> load_files(const std::vector<ManifestFile>& named,
                                             const ImportFiles& files, ErrorList& errors,
                                             std::vector<std::string>& warnings) {
  std::map<std::string, LoadedFile> loaded;
  for (const ManifestFile& f : named) {
    const std::string& bytes = files.at(f.path);
    try {
      loaded.emplace(f.path, load_file(f, bytes, warnings));
    } catch (const AnatomyFileError& e) {
      errors.add(f.pointer, f.path + ": " + e.what());
    }
  }
  return loaded;
}

// An organ outside 1 mm .. 1 m across is a unit mistake, not anatomy: an error
// at the field that names its file, naming the manifest's units for a mesh.
void check_organ_size(const ImportManifest& manifest, const ImportObject& o,
                      const std::string& pointer, const TriangleMesh& mesh, ErrorList& errors) {
  const Box box = bounds(mesh);
  const double size = mesh.vertices.empty() ? 0 : box.extent().maxCoeff();
  if (!(size >= kMinOrganSize && size <= kMaxOrganSize)) {
    std::ostringstream message;
    message << o.file << ": the organ is " << size << " mm across, outside 1 mm .. 1 m"
            << (o.file_field == "mesh" ? " (check \"units\": " + manifest.units + ")" : "");
    errors.add(pointer, message.str());
  }
}

// Every object's surface in LPS millimetres. A label that no voxel carries is
// an error at the object's label (and the object gets no surface).
std::vector<Surface> read_surfaces(const ImportManifest& manifest,
                                   const std::map<std::string, LoadedFile>& loaded,
                                   ErrorList& errors, std::vector<std::string>& warnings) {
  std::vector<Surface> surfaces(manifest.objects.size());
  for (std::size_t i = 0; i < manifest.objects.size(); ++i) {
    const ImportObject& o = manifest.objects[i];
    const std::string pointer = "/objects/" + std::to_string(i) + "/" + o.file_field;
    const LoadedFile& file = loaded.at(o.file);
    if (file.labelmap && label_voxel_count(file.labelmap->labelmap, *o.label) == 0) {
      errors.add("/objects/" + std::to_string(i) + "/label",
                 o.file + ": no voxel carries label " + std::to_string(*o.label) +
                     " (labels present: " + present_labels(file.labelmap->labelmap) + ")");
      continue;
    }
    surfaces[i] = surface_of(manifest, o, file, warnings);
    check_organ_size(manifest, o, pointer, surfaces[i].mesh, errors);
  }
  return surfaces;
}

// The objects by decreasing triangle count: a parallel runner that starts the
// largest surfaces first does not end waiting on one long organ.
std::vector<std::size_t> largest_first(const std::vector<Surface>& surfaces) {
  std::vector<std::size_t> order(surfaces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return surfaces[a].mesh.triangles.size() > surfaces[b].mesh.triangles.size();
  });
  return order;
}

// How an object is decomposed: as the manifest says, else as a tube when
// its name is a tube's or its surface is slender, else as a solid.
struct ShapeChoice {
  OrganShape shape = OrganShape::solid;
  const char* from = "detected";  // "manifest", "preset" or "detected"
  double slenderness = 0;
};

ShapeChoice choose_shape(const ImportObject& o, const TriangleMesh& mesh) {
  ShapeChoice c;
  c.slenderness = slenderness(mesh);
  if (o.shape) {
    c.shape = *o.shape, c.from = "manifest";
  } else if (tubular_organ(o.label_name.value_or(o.name))) {
    c.shape = OrganShape::tube, c.from = "preset";
  } else {
    c.shape = c.slenderness >= kTubeSlenderness ? OrganShape::tube : OrganShape::solid;
  }
  return c;
}

// One object's entry in the report: how its surface was read and, when it
// decomposed (`d` is null when it did not), what the decomposition reached
// against the object's goals.
json object_report(const ImportObject& o, const Surface& surface, const ShapeChoice& shape,
                   const Decomposition* d, double seconds) {
  json r = surface.report;
  r["name"] = o.name;
  r["file"] = o.file;
  r["triangles"] = surface.mesh.triangles.size();
  r["shape"] = shape.shape == OrganShape::tube ? "tube" : "solid";
  r["shape_from"] = shape.from;
  r["slenderness"] = shape.slenderness;
  if (d) {
    r["method"] = d->shape == OrganShape::tube ? "centreline" : "cells";
    r["volume_mm3"] = d->volume;
    r["parts"] = d->parts.size();
    r["points"] = d->hull_vertices;
    r["excess"] = d->excess;
    r["coverage"] = d->coverage;
    r["resolution_mm"] = d->resolution;
    r["open_lines"] = d->open_lines;
    r["max_parts"] = part_budget(o.decomposition, shape.shape);
    r["max_excess"] = o.decomposition.max_excess;
    r["excess_goal_met"] = d->excess <= o.decomposition.max_excess;
    if (d->shape == OrganShape::tube) {
      r["centreline_mm"] = d->centreline_length;
      r["segment_mm"] = d->segment_length;
      r["voxel_mm"] = d->voxel_size;
      r["lumen_mm3"] = d->lumen_volume;
      r["coverage_between_lines"] = d->coverage_between_lines;
    }
  }
  r["seconds"] = seconds;
  return r;
}

// By object, in the manifest's order: its convex parts, or why it could not
// be decomposed, and its entry in the report.
struct Decompositions {
  std::vector<Decomposition> parts;
  std::vector<std::string> failures;  // "" where the object decomposed
  std::vector<json> reports;
};

// Decomposes every object, in parallel when a runner is given. Tasks must not
// throw, so a failure is kept as its message; progress hears, one call at a
// time, of each object that decomposed.
Decompositions decompose_objects(const ImportManifest& manifest,
                                 const std::vector<Surface>& surfaces, const TaskRunner* runner,
                                 const ImportProgress& progress) {
  const std::size_t count = manifest.objects.size();
  Decompositions out{std::vector<Decomposition>(count), std::vector<std::string>(count),
                     std::vector<json>(count)};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const std::vector<std::size_t> order = largest_first(surfaces);
  const SerialRunner serial;
  (runner ? *runner : static_cast<const TaskRunner&>(serial))
      .run(static_cast<int>(count), [&](int task) {
        const std::size_t k = order[static_cast<std::size_t>(task)];
        const ImportObject& o = manifest.objects[k];
        const auto t0 = std::chrono::steady_clock::now();
        const ShapeChoice shape = choose_shape(o, surfaces[k].mesh);
        try {
          DecompositionOptions options = o.decomposition;
          options.shape = shape.shape;
          out.parts[k] = decompose(surfaces[k].mesh, options);
        } catch (const std::exception& e) {
          out.failures[k] = e.what();
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const bool decomposed = out.failures[k].empty();
        json r =
            object_report(o, surfaces[k], shape, decomposed ? &out.parts[k] : nullptr, seconds);
        std::lock_guard<std::mutex> lock(progress_mutex);
        out.reports[k] = r;
        ++done;
        if (progress && decomposed) progress(done, count, r);
      });
  return out;
}

// A failed decomposition is an error at the object's file, in the manifest's
// order whatever order the runner finished them in.
void check_decompositions(const ImportManifest& manifest, const Decompositions& decompositions,
                          ErrorList& errors) {
  for (std::size_t i = 0; i < manifest.objects.size(); ++i)
    if (!decompositions.failures[i].empty())
      errors.add("/objects/" + std::to_string(i) + "/" + manifest.objects[i].file_field,
                 manifest.objects[i].file + ": " + decompositions.failures[i]);
}

// The scene object without its parts: stiffness and max_penetration from the
// manifest, else from the organ's preset, and the report says which.
ObjectSpec scene_object(const ImportObject& o, json& r) {
  const std::optional<OrganPreset> preset = organ_preset(o.label_name.value_or(o.name));
  ObjectSpec object;
  object.name = o.name;
  object.stiffness = o.stiffness ? *o.stiffness : preset->stiffness;
  r["stiffness"] = object.stiffness;
  r["stiffness_from"] = o.stiffness ? "manifest" : "preset";
  if (o.max_penetration_given) {
    object.max_penetration = o.max_penetration;
    r["max_penetration_from"] = "manifest";
  } else if (preset && preset->max_penetration) {
    object.max_penetration = preset->max_penetration;
    r["max_penetration_from"] = "preset";
  }
  if (object.max_penetration) r["max_penetration"] = *object.max_penetration;
  return object;
}

// A decomposition that is usable but not what was asked for is a warning: a
// surface with holes, or an excess above the goal that no cut within the
// part budget lowers.
void warn_about_decomposition(const ImportObject& o, const Decomposition& d,
                              std::vector<std::string>& warnings) {
  if (d.open_lines > 0)
    warnings.push_back(o.file + ": the surface is not closed; " + std::to_string(d.open_lines) +
                       " of " + std::to_string(d.lines) +
                       " measuring lines cross it an odd number of times");
  if (d.excess > o.decomposition.max_excess)
    warnings.push_back(o.name + ": excess " + std::to_string(d.excess) + " is above max_excess " +
                       std::to_string(o.decomposition.max_excess) + " with " +
                       std::to_string(d.parts.size()) + " of max_parts " +
                       std::to_string(part_budget(o.decomposition, d.shape)) +
                       " used (no cut within them lowers it further)");
}

// The scene, each object with its convex parts, and the report over them all
// (but its time, which the caller measures last).
SceneImport assemble_import(const ImportManifest& manifest, Decompositions& decompositions,
                            std::vector<std::string>& warnings) {
  SceneImport result;
  result.scene.name = manifest.name;
  result.scene.coordinate_system = "LPS";  // every file is converted to it
  std::size_t total_parts = 0, total_points = 0;
  for (std::size_t i = 0; i < manifest.objects.size(); ++i) {
    const ImportObject& o = manifest.objects[i];
    Decomposition& d = decompositions.parts[i];
    ObjectSpec object = scene_object(o, decompositions.reports[i]);
    warn_about_decomposition(o, d, warnings);
    object.parts = std::move(d.parts);
    total_parts += object.parts.size();
    total_points += d.hull_vertices;
    result.scene.objects.push_back(std::move(object));
  }
  json& report = result.report;
  if (!manifest.name.empty()) report["name"] = manifest.name;
  report["coordinate_system"] = "LPS";
  report["units"] = "mm";
  report["objects"] = decompositions.reports;
  report["parts"] = total_parts;
  report["points"] = total_points;
  report["excess_method"] =
      "vertical lines spaced resolution_mm apart in x and y (LPS), each cut exactly with the "
      "organ's surface and with every part's hull";
  report["warnings"] = warnings;
  return result;
}

// The first stages of an import, each on what the one before checked, so it
// stops at the first stage with errors, reporting all of that stage's at once:
// the files given, read, and turned into surfaces.
std::vector<Surface> checked_surfaces(const ImportManifest& manifest, const ImportFiles& files,
                                      std::vector<std::string>& warnings) {
  ErrorList errors;
  const std::vector<ManifestFile> named = manifest_files(manifest);
  check_given_files(named, files, errors);
  errors.throw_if_any();
  const std::map<std::string, LoadedFile> loaded = load_files(named, files, errors, warnings);
  errors.throw_if_any();
  std::vector<Surface> surfaces = read_surfaces(manifest, loaded, errors, warnings);
  errors.throw_if_any();
  return surfaces;
}

std::vector<SourceSurface> sources_of(const ImportManifest& manifest,
                                      const std::vector<Surface>& surfaces) {
  std::vector<SourceSurface> sources;
  for (std::size_t i = 0; i < manifest.objects.size(); ++i) {
    sources.push_back({manifest.objects[i].name, surfaces[i].mesh});
    if (signed_volume(sources.back().mesh) < 0) flip_orientation(sources.back().mesh);
  }
  return sources;
}

}  // namespace

std::vector<SourceSurface> import_sources(const ImportManifest& manifest,
                                          const ImportFiles& files) {
  std::vector<std::string> warnings;
  return sources_of(manifest, checked_surfaces(manifest, files, warnings));
}

// Surfaces, then their decompositions, then the scene: each stage on what the
// one before checked.
SceneImport import_scene(const ImportManifest& manifest, const ImportFiles& files,
                         const TaskRunner* runner, const ImportProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  const std::vector<Surface> surfaces = checked_surfaces(manifest, files, warnings);

  ErrorList errors;
  Decompositions decompositions = decompose_objects(manifest, surfaces, runner, progress);
  check_decompositions(manifest, decompositions, errors);
  errors.throw_if_any();

  SceneImport result = assemble_import(manifest, decompositions, warnings);
  result.sources = sources_of(manifest, surfaces);
  result.report["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace mirsplan::api

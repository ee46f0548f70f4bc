// The import manifest and the import itself, on files made here: frames and
// units land where they say, formats agree, presets fill in, and every bad
// input is an error at its manifest pointer that names the file.
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/scene_import.h>

#include "import/patient_frame.h"
#include "tests/support/api_test_scene.h"
#include "tests/support/mesh_fixture.h"
#include "tests/support/nifti_fixture.h"

namespace mirsplan::api {
namespace {

using test::has_error;
using test::validation_errors;
using testing_support::ascii_stl;
using testing_support::binary_stl;
using testing_support::box_mesh;
using testing_support::sphere_mesh;

json one_mesh(const std::string& file, const std::string& frame = "LPS",
              const std::string& units = "mm") {
  return {{"name", "patient-1"},
          {"coordinate_system", frame},
          {"units", units},
          {"objects", {{{"name", "liver"}, {"mesh", file}}}}};
}

SceneImport run(const json& manifest, const ImportFiles& files) {
  return import_scene(parse_import_manifest(manifest), files);
}

std::vector<FieldError> import_errors(const json& manifest, const ImportFiles& files) {
  return validation_errors([&] { (void)run(manifest, files); });
}

Box bounds_of(const SceneSpec& scene) {
  Box box = Box::empty();
  for (const auto& o : scene.objects)
    for (const auto& p : o.parts)
      for (const Vec3& v : p.points) box.extend(v);
  return box;
}

void expect_box(const Box& box, const Vec3& lo, const Vec3& hi) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(box.min[a], lo[a], 1e-9) << "axis " << a;
    EXPECT_NEAR(box.max[a], hi[a], 1e-9) << "axis " << a;
  }
}

TEST(ImportManifest, FramesAreSignedAxisPermutationsToLps) {
  EXPECT_EQ(*to_lps("LPS"), Eigen::Matrix3d::Identity());
  EXPECT_EQ(*to_lps("RAS"), Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix());
  // HuBMAP: +x left, +y superior, +z anterior -> (x, -z, y).
  EXPECT_EQ(*to_lps("LSA") * Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, -3, 2));
  EXPECT_FALSE(to_lps("LPX"));
  EXPECT_FALSE(to_lps("LRS"));
  EXPECT_FALSE(to_lps("LP"));
}

TEST(ImportManifest, EveryMistakeIsReportedAtItsPointer) {
  const json doc = {
      {"coordinate_system", "LLS"},
      {"units", "inch"},
      {"colour", "red"},
      {"decomposition", {{"max_parts", 0}, {"max_excess", -1}, {"surface_points", 2}}},
      {"objects",
       {{{"name", "liver"}, {"mesh", "a.stl"}, {"labelmap", "b.nii"}},
        {{"name", "liver"}, {"mesh", "/etc/passwd"}},
        {{"name", "colon"}, {"labelmap", "seg.nii.gz"}},
        {{"name", "kidney"}, {"mesh", "k.stl"}, {"label", 3}},
        {{"name", "spleen"}, {"labelmap", "seg.nii.gz"}, {"label", "spleeen"}},
        {{"name", "mystery"}, {"mesh", "m.stl"}},
        {{"name", "twice"}, {"mesh", "seg.nii.gz"}, {"stiffness", 1}},
        {{"name", "liver2"},
         {"mesh", "l2.stl"},
         {"stiffness", 1},
         {"shape", "pipe"},
         {"decomposition", {{"segment_length", 0}}}}}}};
  const auto errors = validation_errors([&] { (void)parse_import_manifest(doc); });
  EXPECT_TRUE(has_error(errors, "/coordinate_system", "not a patient frame"));
  EXPECT_TRUE(has_error(errors, "/units", "unknown unit"));
  EXPECT_TRUE(has_error(errors, "/colour", ""));
  EXPECT_TRUE(has_error(errors, "/decomposition/max_parts", ""));
  EXPECT_TRUE(has_error(errors, "/decomposition/max_excess", ""));
  EXPECT_TRUE(has_error(errors, "/decomposition/surface_points", ""));
  EXPECT_TRUE(has_error(errors, "/objects/0/labelmap", "either \"mesh\" or \"labelmap\""));
  EXPECT_TRUE(has_error(errors, "/objects/1/name", "duplicate name"));
  EXPECT_TRUE(has_error(errors, "/objects/1/mesh", "not a relative file path"));
  EXPECT_TRUE(has_error(errors, "/objects/2", "needs \"label\""));
  EXPECT_TRUE(has_error(errors, "/objects/3/label", "for labelmap objects"));
  EXPECT_TRUE(has_error(errors, "/objects/4/label", "not a TotalSegmentator label name"));
  EXPECT_TRUE(has_error(errors, "/objects/5/stiffness", "no preset covers \"mystery\""));
  EXPECT_TRUE(has_error(errors, "/objects/6/mesh", "named as a labelmap by another object"));
  EXPECT_TRUE(has_error(errors, "/objects/7/shape", "unknown shape"));
  EXPECT_TRUE(has_error(errors, "/objects/7/decomposition/segment_length", ""));
}

TEST(ImportManifest, PerObjectDecompositionOverridesTheDefault) {
  const ImportManifest m = parse_import_manifest(
      {{"decomposition", {{"max_parts", 8}, {"max_excess", 0.2}}},
       {"objects",
        {{{"name", "liver"}, {"mesh", "l.stl"}},
         {{"name", "colon"}, {"mesh", "c.stl"}, {"decomposition", {{"max_parts", 64}}}}}}});
  EXPECT_EQ(m.objects[0].decomposition.max_parts, 8);
  EXPECT_EQ(m.objects[1].decomposition.max_parts, 64);
  EXPECT_EQ(m.objects[1].decomposition.max_excess, 0.2);
  EXPECT_EQ(m.coordinate_system, "LPS");
  EXPECT_EQ(m.units, "mm");
  ASSERT_EQ(manifest_files(m).size(), 2u);
  EXPECT_EQ(manifest_files(m)[1].pointer, "/objects/1/mesh");
}

TEST(SceneImport, ABoxInRasCentimetresLandsInLpsMillimetres) {
  const std::string stl = binary_stl(box_mesh({0, 0, 0}, {1, 2, 3}));
  const SceneImport imported = run(one_mesh("box.stl", "RAS", "cm"), {{"box.stl", stl}});
  ASSERT_EQ(imported.scene.objects.size(), 1u);
  const ObjectSpec& liver = imported.scene.objects[0];
  ASSERT_EQ(liver.parts.size(), 1u);
  EXPECT_EQ(liver.parts[0].points.size(), 8u);
  expect_box(bounds_of(imported.scene), {-10, -20, 0}, {0, 0, 30});
  // The preset fills stiffness and max_penetration, and the report says so.
  EXPECT_EQ(liver.stiffness, 2.0);
  EXPECT_EQ(liver.max_penetration, 6.0);
  const json& r = imported.report["objects"][0];
  EXPECT_EQ(r["stiffness_from"], "preset");
  EXPECT_EQ(r["coordinate_system"], "RAS");
  EXPECT_EQ(r["format"], "stl");
  EXPECT_NEAR(r["volume_mm3"].get<double>(), 6000.0, 1e-6);
  EXPECT_NEAR(r["coverage"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(r["parts"], 1);
  // What the scene document parser and builder take, as POST /v1/scenes does.
  EXPECT_NO_THROW(build_scene(parse_scene(scene_to_json(imported.scene))));
}

// A tube of radius 4 and length 200 along x (caps flat): slender enough to
// be found a tube by its shape.
TriangleMesh rod() {
  return testing_support::tube_mesh([](double s) { return Eigen::Vector3d(200 * s, 0, 0); }, 4, 40,
                                    16, Eigen::Vector3d::UnitZ());
}

TEST(SceneImport, TubesAreFoundByNameByShapeOrByTheManifest) {
  const std::string stl = binary_stl(rod());
  // "liver" is a solid organ's name, but the rod is slender: detected.
  const SceneImport detected = run(one_mesh("rod.stl"), {{"rod.stl", stl}});
  const json& d = detected.report["objects"][0];
  EXPECT_EQ(d["shape"], "tube");
  EXPECT_EQ(d["shape_from"], "detected");
  EXPECT_EQ(d["method"], "centreline");
  EXPECT_EQ(d["max_parts"], 1024);
  EXPECT_NEAR(d["centreline_mm"].get<double>(), 200.0, 10.0);
  EXPECT_NEAR(d["segment_mm"].get<double>(), 4.0, 0.5);  // half the diameter
  EXPECT_GT(d["slenderness"].get<double>(), kTubeSlenderness);
  EXPECT_GE(detected.scene.objects[0].parts.size(), 40u);
  EXPECT_GE(d["coverage"].get<double>(), 0.999);
  // The manifest can say otherwise: one convex hull of a straight rod.
  json solid = one_mesh("rod.stl");
  solid["objects"][0]["shape"] = "solid";
  const SceneImport cells = run(solid, {{"rod.stl", stl}});
  EXPECT_EQ(cells.report["objects"][0]["method"], "cells");
  EXPECT_EQ(cells.report["objects"][0]["shape_from"], "manifest");
  EXPECT_EQ(cells.report["objects"][0]["max_parts"], 32);
  EXPECT_EQ(cells.scene.objects[0].parts.size(), 1u);
  // A tube's name picks the tube method whatever the shape, with its own
  // segment length.
  json named = one_mesh("box.stl");
  named["objects"][0]["name"] = "ureter_left";
  named["objects"][0]["decomposition"] = {{"segment_length", 2.5}};
  const SceneImport ureter =
      run(named, {{"box.stl", binary_stl(box_mesh({0, 0, 0}, {10, 10, 10}))}});
  EXPECT_EQ(ureter.report["objects"][0]["shape_from"], "preset");
  EXPECT_EQ(ureter.report["objects"][0]["method"], "centreline");
  EXPECT_EQ(ureter.report["objects"][0]["segment_mm"], 2.5);
}

TEST(SceneImport, ManifestValuesWinOverPresets) {
  json manifest = one_mesh("box.stl");
  manifest["objects"][0]["stiffness"] = 7.5;
  manifest["objects"][0]["max_penetration"] = 1.0;
  const SceneImport imported =
      run(manifest, {{"box.stl", binary_stl(box_mesh({0, 0, 0}, {10, 10, 10}))}});
  EXPECT_EQ(imported.scene.objects[0].stiffness, 7.5);
  EXPECT_EQ(imported.scene.objects[0].max_penetration, 1.0);
  EXPECT_EQ(imported.report["objects"][0]["stiffness_from"], "manifest");
}

TEST(SceneImport, BinaryAndAsciiStlOfTheSameShapeGiveTheSameScene) {
  const TriangleMesh sphere = sphere_mesh(15.0, 2);
  const SceneImport a = run(one_mesh("s.stl"), {{"s.stl", binary_stl(sphere)}});
  const SceneImport b = run(one_mesh("s.stl"), {{"s.stl", ascii_stl(sphere)}});
  EXPECT_EQ(scene_to_json(a.scene), scene_to_json(b.scene));
  EXPECT_EQ(a.scene.objects[0].parts.size(), 1u);
}

TEST(SceneImport, ASpaceNoteInTheStlHeaderWinsOverTheManifest) {
  const std::string stl = binary_stl(box_mesh({0, 0, 0}, {10, 20, 30}), "SPACE=RAS");
  const SceneImport imported = run(one_mesh("box.stl", "LPS"), {{"box.stl", stl}});
  expect_box(bounds_of(imported.scene), {-10, -20, 0}, {0, 0, 30});
  EXPECT_EQ(imported.report["objects"][0]["coordinate_system_from"], "file");
  ASSERT_EQ(imported.report["warnings"].size(), 1u);
  EXPECT_NE(imported.report["warnings"][0].get<std::string>().find("SPACE=RAS"), std::string::npos);
}

// Two balls of labels 3 and 4 in a 16^3 volume with 2 mm voxels at offset
// (-10, 20, 5): the sform, or the same transform as a qform only.
testing_support::Fixture two_balls(bool qform_only) {
  testing_support::Fixture f;
  f.volume = testing_support::ball(16, 16, 16, 3.5);
  for (std::int64_t k = 0; k < 16; ++k)  // label 4: a 2x2x2 block in a corner
    for (std::int64_t j = 0; j < 2; ++j)
      for (std::int64_t i = 0; i < 2; ++i) f.volume.labels[i + 16 * (j + 16 * k)] = k < 2 ? 4 : 0;
  const Eigen::Vector3d offset(-10, 20, 5);
  if (qform_only) {
    f.qform_code = 1;
    f.qform.spacing = {2, 2, 2};
    f.qform.offset = offset;
  } else {
    f.sform_code = 1;
    f.sform.topLeftCorner<3, 3>() *= 2.0;
    f.sform.topRightCorner<3, 1>() = offset;
  }
  return f;
}

json labelmap_manifest(const json& label) {
  return {
      {"objects",
       {{{"name", "organ"}, {"labelmap", "seg.nii.gz"}, {"label", label}, {"stiffness", 1.0}}}}};
}

TEST(SceneImport, LabelmapVoxelsLandWhereTheTransformSaysInLps) {
  for (bool qform_only : {false, true}) {
    const std::string bytes = testing_support::gzip(testing_support::nifti(two_balls(qform_only)));
    const SceneImport imported = run(labelmap_manifest(4), {{"seg.nii.gz", bytes}});
    // Voxels i, j, k in 0..1 have centres at offset + 2 * index; their cells
    // reach a voxel's half beyond: RAS x in [-11, -7], y in [19, 23], z in [4, 8].
    expect_box(bounds_of(imported.scene), {7, -23, 4}, {11, -19, 8});
    const json& r = imported.report["objects"][0];
    EXPECT_EQ(r["transform"], qform_only ? "qform" : "sform");
    EXPECT_EQ(r["voxels"], 8);
    EXPECT_NEAR(r["volume_mm3"].get<double>(), 64.0, 1e-9);  // 8 voxels of 8 mm³
    EXPECT_EQ(imported.scene.objects[0].parts.size(), 1u);
  }
}

TEST(SceneImport, LabelsByTotalSegmentatorName) {
  testing_support::Fixture f = two_balls(false);
  for (auto& l : f.volume.labels)
    l = l == 3 ? 5 : l;  // 5 is the liver in TotalSegmentator's total task
  const SceneImport imported =
      run(labelmap_manifest("liver"), {{"seg.nii.gz", testing_support::nifti(f)}});
  EXPECT_EQ(imported.report["objects"][0]["label"], 5);
  EXPECT_EQ(imported.report["objects"][0]["label_name"], "liver");
}

TEST(SceneImport, BadFilesAreErrorsAtTheirPointerNamingTheFile) {
  const std::string box = binary_stl(box_mesh({0, 0, 0}, {10, 10, 10}));
  // Truncated and empty.
  EXPECT_TRUE(has_error(import_errors(one_mesh("a.stl"), {{"a.stl", box.substr(0, 200)}}),
                        "/objects/0/mesh", "a.stl: "));
  EXPECT_TRUE(
      has_error(import_errors(one_mesh("a.stl"), {{"a.stl", ""}}), "/objects/0/mesh", "a.stl: "));
  // Flat: no volume.
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  EXPECT_TRUE(has_error(import_errors(one_mesh("f.stl"), {{"f.stl", binary_stl(flat)}}),
                        "/objects/0/mesh", "f.stl: the surface encloses no volume"));
  // Open: a box without its top.
  TriangleMesh open = box_mesh({0, 0, 0}, {10, 10, 10});
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
  EXPECT_TRUE(has_error(import_errors(one_mesh("o.stl"), {{"o.stl", binary_stl(open)}}),
                        "/objects/0/mesh", "o.stl: "));
  // Not finite.
  std::string nan = ascii_stl(box_mesh({0, 0, 0}, {10, 10, 10}));
  nan.replace(nan.find("vertex 0 0 0"), 12, "vertex nan 0 0");
  EXPECT_TRUE(
      has_error(import_errors(one_mesh("n.stl"), {{"n.stl", nan}}), "/objects/0/mesh", "n.stl: "));
  // Unknown format.
  EXPECT_TRUE(has_error(import_errors(one_mesh("a.xyz"), {{"a.xyz", box}}), "/objects/0/mesh",
                        "a.xyz: unknown mesh format"));
  // Units that make the organ smaller than 1 mm or larger than 1 m.
  const std::string tiny = binary_stl(box_mesh({0, 0, 0}, {0.5, 0.5, 0.5}));
  EXPECT_TRUE(has_error(import_errors(one_mesh("t.stl"), {{"t.stl", tiny}}), "/objects/0/mesh",
                        "check \"units\""));
  EXPECT_TRUE(has_error(import_errors(one_mesh("a.stl", "LPS", "m"), {{"a.stl", box}}),
                        "/objects/0/mesh", "outside 1 mm .. 1 m"));
}

TEST(SceneImport, MissingExtraAndMislabelledFilesAreErrors) {
  const std::string box = binary_stl(box_mesh({0, 0, 0}, {10, 10, 10}));
  EXPECT_TRUE(has_error(import_errors(one_mesh("a.stl"), {}), "/objects/0/mesh",
                        "a.stl: the manifest names this file but it was not given"));
  EXPECT_TRUE(has_error(import_errors(one_mesh("a.stl"), {{"a.stl", box}, {"b.stl", box}}), "",
                        "b.stl: this file was given but the manifest does not name it"));
  const std::string seg = testing_support::nifti(two_balls(false));
  EXPECT_TRUE(has_error(import_errors(labelmap_manifest(9), {{"seg.nii.gz", seg}}),
                        "/objects/0/label", "no voxel carries label 9 (labels present: 3, 4)"));
  EXPECT_TRUE(has_error(import_errors(labelmap_manifest(3), {{"seg.nii.gz", "not a nifti"}}),
                        "/objects/0/labelmap", "seg.nii.gz: "));
  json wrong_suffix = labelmap_manifest(3);
  wrong_suffix["objects"][0]["labelmap"] = "seg.img";
  EXPECT_TRUE(has_error(import_errors(wrong_suffix, {{"seg.img", seg}}), "/objects/0/labelmap",
                        "unknown labelmap format"));
}

}  // namespace
}  // namespace mirsplan::api

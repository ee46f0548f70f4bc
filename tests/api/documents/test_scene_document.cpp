#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_corners;
using test::cube_scene_spec;
using test::has_error;
using test::validation_errors;

json cube_points(double x0) {
  json points = json::array();
  for (const Vec3& p : cube_corners(Vec3(x0, 0, 0), 10)) points.push_back({p.x(), p.y(), p.z()});
  return points;
}

json object_doc(const std::string& name, double x0) {
  return {{"name", name}, {"stiffness", 1.0}, {"parts", {{{"points", cube_points(x0)}}}}};
}

std::vector<FieldError> scene_errors(const json& doc) {
  return validation_errors([&] { (void)parse_scene(doc); });
}

TEST(SceneDocument, ParsesObjectsPartsAndOptionalFields) {
  json doc = {{"name", "abdomen-1.v2"},
              {"objects",
               {{{"name", "liver"},
                 {"stiffness", 2.5},
                 {"max_penetration", 0},
                 {"parts", {{{"points", cube_points(0)}}, {{"points", cube_points(20)}}}}},
                object_doc("kidney_L", 40)}}};
  const SceneSpec spec = parse_scene(doc);
  EXPECT_EQ(spec.name, "abdomen-1.v2");
  ASSERT_EQ(spec.objects.size(), 2u);
  EXPECT_EQ(spec.objects[0].name, "liver");
  EXPECT_EQ(spec.objects[0].stiffness, 2.5);
  ASSERT_TRUE(spec.objects[0].max_penetration.has_value());
  EXPECT_EQ(*spec.objects[0].max_penetration, 0.0);
  ASSERT_EQ(spec.objects[0].parts.size(), 2u);
  ASSERT_EQ(spec.objects[0].parts[1].points.size(), 8u);
  EXPECT_EQ(spec.objects[0].parts[1].points[7], Vec3(30, 10, 10));
  EXPECT_FALSE(spec.objects[1].max_penetration.has_value());
}

TEST(SceneDocument, NameIsOptional) {
  const SceneSpec spec = parse_scene({{"objects", {object_doc("a", 0)}}});
  EXPECT_EQ(spec.name, "");
}

TEST(SceneDocument, PointsShorthandIsOnePart) {
  const SceneSpec spec = parse_scene(
      {{"objects", {{{"name", "gallbladder"}, {"stiffness", 3}, {"points", cube_points(5)}}}}});
  ASSERT_EQ(spec.objects[0].parts.size(), 1u);
  EXPECT_EQ(spec.objects[0].parts[0].points.size(), 8u);
  EXPECT_EQ(spec.objects[0].stiffness, 3.0);
}

TEST(SceneDocument, DocumentMustBeAnObjectWithObjects) {
  EXPECT_TRUE(has_error(scene_errors(json::array()), "", "must be an object"));
  EXPECT_TRUE(has_error(scene_errors(json::object()), "/objects", "is required"));
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", json::array()}}), "/objects", "at least one object"));
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", json::array({42})}}), "/objects/0", "must be an object"));
  EXPECT_TRUE(has_error(scene_errors({{"objects", 3}}), "/objects", "must be an array"));
}

TEST(SceneDocument, NamesMustMatchThePattern) {
  json doc = {{"name", "my scene"},
              {"objects", {object_doc("liver!", 0), object_doc(std::string(65, 'a'), 20)}}};
  const auto errors = scene_errors(doc);
  EXPECT_TRUE(has_error(errors, "/name", "[A-Za-z0-9_.-]{1,64}"));
  EXPECT_TRUE(has_error(errors, "/objects/0/name", "[A-Za-z0-9_.-]{1,64}"));
  EXPECT_TRUE(has_error(errors, "/objects/1/name", "[A-Za-z0-9_.-]{1,64}"));
  EXPECT_EQ(errors.size(), 3u);

  EXPECT_NO_THROW(parse_scene({{"objects", {object_doc(std::string(64, 'a'), 0)}}}));
  EXPECT_TRUE(has_error(scene_errors({{"name", ""}, {"objects", {object_doc("a", 0)}}}), "/name",
                        "must match"));
  EXPECT_TRUE(has_error(scene_errors({{"name", 7}, {"objects", {object_doc("a", 0)}}}), "/name",
                        "must be a string"));
}

TEST(SceneDocument, ObjectNameIsRequired) {
  json object = object_doc("a", 0);
  object.erase("name");
  EXPECT_TRUE(has_error(scene_errors({{"objects", {object}}}), "/objects/0/name", "is required"));
}

TEST(SceneDocument, DuplicateNameIsReportedAtTheSecondNamingTheFirst) {
  json doc = {
      {"objects", {object_doc("liver", 0), object_doc("kidney", 20), object_doc("liver", 40)}}};
  const auto errors = scene_errors(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/objects/2/name");
  EXPECT_NE(errors[0].message.find("object 0"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[0].message.find("liver"), std::string::npos) << errors[0].message;
}

TEST(SceneDocument, StiffnessMustBePositiveAndFinite) {
  for (const json& bad : {json(0), json(-1.5), json("2"), json(true), json(nullptr)}) {
    json object = object_doc("a", 0);
    object["stiffness"] = bad;
    EXPECT_EQ(scene_errors({{"objects", {object}}}).at(0).pointer, "/objects/0/stiffness")
        << bad.dump();
  }
  json object = object_doc("a", 0);
  object["stiffness"] = 0;
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {object}}}), "/objects/0/stiffness", "greater than 0"));
  object["stiffness"] = "2";
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {object}}}), "/objects/0/stiffness", "must be a number"));
  object.erase("stiffness");
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {object}}}), "/objects/0/stiffness", "is required"));
}

TEST(SceneDocument, MaxPenetrationMustBeNonNegativeAndFinite) {
  json object = object_doc("a", 0);
  object["max_penetration"] = -0.1;
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {object}}}), "/objects/0/max_penetration", "at least 0"));
  object["max_penetration"] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {object}}}), "/objects/0/max_penetration", "finite"));
  object["max_penetration"] = 0;
  EXPECT_EQ(*parse_scene({{"objects", {object}}}).objects[0].max_penetration, 0.0);
}

TEST(SceneDocument, PartsAndPointsTogetherOrNeitherAreErrors) {
  json both = object_doc("a", 0);
  both["points"] = cube_points(0);
  EXPECT_TRUE(has_error(scene_errors({{"objects", {both}}}), "/objects/0/points", "not both"));
  json neither = object_doc("a", 0);
  neither.erase("parts");
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {neither}}}), "/objects/0", "\"parts\" or \"points\""));
  json no_parts = object_doc("a", 0);
  no_parts["parts"] = json::array();
  EXPECT_TRUE(
      has_error(scene_errors({{"objects", {no_parts}}}), "/objects/0/parts", "at least one part"));
  json part_without_points = object_doc("a", 0);
  // json::array: a braced list of one json is an array for GCC, a copy for clang.
  part_without_points["parts"] = json::array({json::object()});
  EXPECT_TRUE(has_error(scene_errors({{"objects", {part_without_points}}}),
                        "/objects/0/parts/0/points", "is required"));
}

TEST(SceneDocument, APartNeedsFourPoints) {
  json small = object_doc("c", 40);
  small["parts"][0]["points"] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  json doc = {{"objects", {object_doc("a", 0), object_doc("b", 20), small}}};
  const auto errors = scene_errors(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/objects/2/parts/0/points");
  EXPECT_EQ(errors[0].message, "3 points, a part needs at least 4");

  json shorthand = {{"name", "d"}, {"stiffness", 1}, {"points", json::array()}};
  EXPECT_TRUE(has_error(scene_errors({{"objects", {shorthand}}}), "/objects/0/points",
                        "0 points, a part needs at least 4"));
}

TEST(SceneDocument, EachPointIsThreeFiniteNumbers) {
  json object = object_doc("a", 0);
  object["parts"].push_back({{"points", cube_points(20)}});
  object["parts"][1]["points"][5] = {1, 2};
  object["parts"][1]["points"][6] = {1, 2, 3, 4};
  object["parts"][1]["points"][7] = 3;
  object["parts"][0]["points"][2] = {1, "x", 3};
  object["parts"][0]["points"][3] = {1, 2, true};
  const auto errors = scene_errors({{"objects", {object}}});
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/1/points/5", "has 2 values"));
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/1/points/6", "has 4 values"));
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/1/points/7", "must be an array of 3 numbers"));
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/0/points/2/1", "must be a number"));
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/0/points/3/2", "must be a number"));
  EXPECT_EQ(errors.size(), 5u);
}

TEST(SceneDocument, UnknownFieldsAreErrorsAtEveryLevel) {
  json doc = {{"objects", {object_doc("a", 0)}}, {"colour", "red"}};
  doc["objects"][0]["stifness"] = 2;
  doc["objects"][0]["parts"][0]["normals"] = json::array();
  const auto errors = scene_errors(doc);
  EXPECT_TRUE(has_error(errors, "/colour", "unknown field"));
  EXPECT_TRUE(has_error(errors, "/objects/0/stifness", "unknown field"));
  EXPECT_TRUE(has_error(errors, "/objects/0/parts/0/normals", "unknown field"));
  EXPECT_EQ(errors.size(), 3u);
}

TEST(SceneDocument, UnknownFieldPointerEscapesTheKey) {
  json doc = {{"objects", {object_doc("a", 0)}}, {"a/b~c", 1}};
  EXPECT_TRUE(has_error(scene_errors(doc), "/a~1b~0c", "unknown field"));
}

TEST(SceneDocument, CollectsAllErrorsAtOnce) {
  json bad_point = object_doc("kidney", 20);
  bad_point["parts"][0]["points"][0] = {0, 0};
  json doc = {{"name", "bad name"},
              {"objects",
               {{{"name", "liver"}, {"stiffness", -1}, {"points", {{0, 0, 0}}}},
                bad_point,
                object_doc("liver", 40)}},
              {"extra", 1}};
  const auto errors = scene_errors(doc);
  EXPECT_TRUE(has_error(errors, "/extra", "unknown field"));
  EXPECT_TRUE(has_error(errors, "/name", "must match"));
  EXPECT_TRUE(has_error(errors, "/objects/0/stiffness", "greater than 0"));
  EXPECT_TRUE(has_error(errors, "/objects/0/points", "1 point, a part needs at least 4"));
  EXPECT_TRUE(has_error(errors, "/objects/1/parts/0/points/0", "has 2 values"));
  EXPECT_TRUE(has_error(errors, "/objects/2/name", "object 0"));
  EXPECT_EQ(errors.size(), 6u);
}

TEST(SceneDocument, ManyErrorsAreCutOffWithANote) {
  json points = json::array();
  for (int i = 0; i < 30000; ++i) points.push_back({i, "y", 0});
  const auto errors =
      scene_errors({{"objects", {{{"name", "a"}, {"stiffness", 1}, {"points", points}}}}});
  ASSERT_EQ(errors.size(), 101u);
  EXPECT_EQ(errors[0].pointer, "/objects/0/points/0/1");
  EXPECT_EQ(errors[99].pointer, "/objects/0/points/99/1");
  EXPECT_EQ(errors[100].pointer, "");
  EXPECT_NE(errors[100].message.find("29900 more errors omitted"), std::string::npos)
      << errors[100].message;
}

TEST(SceneDocument, LargeValidCloudParses) {
  json points = json::array();
  for (int i = 0; i < 40000; ++i) points.push_back({i % 7, (i / 7) % 11, i * 0.25});
  const SceneSpec spec =
      parse_scene({{"objects", {{{"name", "a"}, {"stiffness", 1}, {"points", points}}}}});
  ASSERT_EQ(spec.objects[0].parts[0].points.size(), 40000u);
  EXPECT_EQ(spec.objects[0].parts[0].points[39999],
            Vec3(39999 % 7, (39999 / 7) % 11, 39999 * 0.25));
}

TEST(BuildScene, BuildsTheHulls) {
  const Scene scene = build_scene(cube_scene_spec());
  ASSERT_EQ(scene.objects().size(), 2u);
  EXPECT_EQ(scene.objects()[1].name, "kidney");
  EXPECT_EQ(scene.part_count(), 3u);
  EXPECT_EQ(scene.bounds().min, Vec3(0, 0, 0));
  EXPECT_EQ(scene.bounds().max, Vec3(30, 10, 10));
}

json coplanar_points() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}}; }

TEST(BuildScene, DegeneratePartPointsAtItsPoints) {
  json doc = {{"objects", {object_doc("a", 0), object_doc("b", 20)}}};
  doc["objects"][1]["parts"].push_back({{"points", coplanar_points()}});
  const SceneSpec spec = parse_scene(doc);  // valid as a document; the hull is what fails
  const auto errors = validation_errors([&] { (void)build_scene(spec, &doc); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/objects/1/parts/1/points");
  EXPECT_FALSE(errors[0].message.empty());
  // Without the document the parts form is assumed.
  EXPECT_EQ(validation_errors([&] { (void)build_scene(spec); }).at(0).pointer,
            "/objects/1/parts/1/points");
}

TEST(BuildScene, DegenerateShorthandPointsAtTheObjectsPoints) {
  json doc = {
      {"objects",
       {object_doc("a", 0), {{"name", "flat"}, {"stiffness", 1}, {"points", coplanar_points()}}}}};
  const SceneSpec spec = parse_scene(doc);
  EXPECT_EQ(validation_errors([&] { (void)build_scene(spec, &doc); }).at(0).pointer,
            "/objects/1/points");
}

TEST(BuildScene, ObjectLevelErrorPointsAtTheObject) {
  SceneSpec spec = cube_scene_spec();
  spec.objects[1].parts.clear();  // a SceneSpec made in code, never validated
  const auto errors = validation_errors([&] { (void)build_scene(spec); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/objects/1");
}

TEST(SceneToJson, WritesPartsAndRoundTrips) {
  SceneSpec spec = cube_scene_spec();
  spec.objects[0].parts[0].points[3] = Vec3(0.1 + 0.2, 1.0 / 3.0, -1e-12);
  const json doc = scene_to_json(spec);
  EXPECT_EQ(doc["name"], "cubes");
  EXPECT_FALSE(doc["objects"][0].contains("points"));
  EXPECT_FALSE(doc["objects"][0].contains("max_penetration"));
  EXPECT_EQ(doc["objects"][1]["max_penetration"], 1.5);
  ASSERT_EQ(doc["objects"][1]["parts"].size(), 2u);
  // Through text, as it travels: doubles are written round-trip exact.
  const SceneSpec back = parse_scene(parse_json_text(doc.dump()));
  EXPECT_EQ(back.name, spec.name);
  ASSERT_EQ(back.objects.size(), spec.objects.size());
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].name, spec.objects[i].name);
    EXPECT_EQ(back.objects[i].stiffness, spec.objects[i].stiffness);
    EXPECT_EQ(back.objects[i].max_penetration, spec.objects[i].max_penetration);
    ASSERT_EQ(back.objects[i].parts.size(), spec.objects[i].parts.size());
    for (std::size_t j = 0; j < spec.objects[i].parts.size(); ++j) {
      EXPECT_EQ(back.objects[i].parts[j].points, spec.objects[i].parts[j].points);
    }
  }
}

TEST(SceneToJson, OmitsAnEmptySceneName) {
  SceneSpec spec = cube_scene_spec();
  spec.name.clear();
  EXPECT_FALSE(scene_to_json(spec).contains("name"));
}

}  // namespace
}  // namespace mirsplan::api

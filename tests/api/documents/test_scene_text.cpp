// read_valid_scene_text and scene_text against the JSON-tree path they stand
// in for: the same spec, bit for bit, or no answer; the same text as dump().
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene_spec;
using test::validation_errors;

// Same bits: +0 and -0 differ, as they would in the stored text ("0.0", "-0.0").
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_spec(const SceneSpec& a, const SceneSpec& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(same_bits(x.stiffness, y.stiffness));
    ASSERT_EQ(x.max_penetration.has_value(), y.max_penetration.has_value());
    if (x.max_penetration) {
      EXPECT_TRUE(same_bits(*x.max_penetration, *y.max_penetration));
    }
    ASSERT_EQ(x.parts.size(), y.parts.size());
    for (std::size_t j = 0; j < x.parts.size(); ++j) {
      ASSERT_EQ(x.parts[j].points.size(), y.parts[j].points.size());
      for (std::size_t k = 0; k < x.parts[j].points.size(); ++k)
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(same_bits(x.parts[j].points[k][c], y.parts[j].points[k][c]))
              << "object " << i << " part " << j << " point " << k << " coordinate " << c;
    }
  }
}

SceneSpec tree_path(const std::string& text) { return parse_scene(parse_json_text(text)); }

const char* kCube = "[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],[1,1,1]";

std::string object_with(const std::string& points) {
  return R"({"objects":[{"name":"liver","stiffness":2,"points":[)" + points + "]}]}";
}

TEST(SceneText, ValidDocumentsGiveTheTreePathsSpecBitForBit) {
  const std::string cube = kCube;
  const std::vector<std::string> documents = {
      // Every field, both forms, keys in any order, JSON's four whitespace characters.
      " {\n\t\"name\" : \"abdomen-1.v2\",\r\n \"objects\": [ {\"parts\": [{\"points\": [" + cube +
          "]}, {\"points\": [" + cube +
          ",[0.5,0.5,2]]}], \"max_penetration\": 0,"
          " \"stiffness\": 2.5, \"name\": \"liver\"}, {\"name\": \"kidney_L\", \"stiffness\": "
          "1e1, \"points\": [" +
          cube + "]}]} \n",
      // Numbers at the edges of the grammar and of a double's range. "-0" is the
      // integer 0 to the tree's parser; "-0.0" is minus zero.
      object_with(cube + ",[-0,-0.0,-0e0],[0.1,1E2,1e+2],[1.5e-3,-2.5E-7,123456789012345678901]"),
      object_with(cube + ",[4.9e-324,2.2250738585072014e-308,1.7976931348623157e308]"),
      object_with(cube + ",[9007199254740993,-9223372036854775809,18446744073709551617]"),
      object_with(cube + ",[0.30000000000000004,3.141592653589793238462643383279,1e-320]"),
  };
  for (const std::string& text : documents) {
    const std::optional<SceneSpec> fast = read_valid_scene_text(text);
    ASSERT_TRUE(fast.has_value()) << text;
    expect_same_spec(*fast, tree_path(text));
  }
  const SceneSpec zeros = *read_valid_scene_text(documents[1]);
  const Vec3& p = zeros.objects[0].parts[0].points[8];
  EXPECT_FALSE(std::signbit(p.x()));  // "-0"
  EXPECT_TRUE(std::signbit(p.y()));   // "-0.0"
  EXPECT_TRUE(std::signbit(p.z()));   // "-0e0"
}

TEST(SceneText, AnythingElseIsLeftToTheTreePathWithItsErrors) {
  const std::string cube = kCube;
  struct Case {
    std::string text;
    std::string pointer;  // of the tree path's first error
  };
  const std::vector<Case> invalid = {
      {"", ""},
      {"[]", ""},
      {"{}", "/objects"},
      {R"({"objects":[]})", "/objects"},
      {R"({"name":"a b","objects":[{"name":"l","stiffness":1,"points":[)" + cube + "]}]}", "/name"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + "]}]} x", ""},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + "]}],\"extra\":1}", "/extra"},
      {R"({"objects":[{"name":"l","stiffness":1,"stiffness":2,"points":[)" + cube + "]}]}",
       "/objects/0/stiffness"},
      {R"({"objects":[{"name":"l","stiffness":0,"points":[)" + cube + "]}]}",
       "/objects/0/stiffness"},
      {R"({"objects":[{"name":"l","stiffness":"1","points":[)" + cube + "]}]}",
       "/objects/0/stiffness"},
      {R"({"objects":[{"name":"l","stiffness":1,"max_penetration":-1,"points":[)" + cube + "]}]}",
       "/objects/0/max_penetration"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[[0,0,0],[1,0,0],[0,1,0]]}]})",
       "/objects/0/points"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[1,2]]}]}",
       "/objects/0/points/8"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[1,2,1e400]]}]}",
       "/objects/0/points/8/2"},
      {R"({"objects":[{"name":"l","stiffness":1,"parts":[],"points":[)" + cube + "]}]}",
       "/objects/0/points"},
      {R"({"objects":[{"name":"l","stiffness":1,"parts":[]}]})", "/objects/0/parts"},
      {R"({"objects":[{"name":"l","stiffness":1,"parts":[{"points":[)" + cube +
           "],\"extra\":0}]}]}",
       "/objects/0/parts/0/extra"},
      {R"({"objects":[{"name":"l","stiffness":1}]})", "/objects/0"},
      {R"({"objects":[{"stiffness":1,"points":[)" + cube + "]}]}", "/objects/0/name"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube +
           R"(]},{"name":"l","stiffness":1,"points":[)" + cube + "]}]}",
       "/objects/1/name"},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[01,0,0]]}]}", ""},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[1.,0,0]]}]}", ""},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[+1,0,0]]}]}", ""},
      {R"({"objects":[{"name":"l","stiffness":1,"points":[)" + cube + ",[1,0,0],]}]}", ""},
  };
  for (const Case& c : invalid) {
    EXPECT_FALSE(read_valid_scene_text(c.text).has_value()) << c.text;
    const auto tree = validation_errors([&] { (void)tree_path(c.text); });
    const auto text = validation_errors([&] { (void)parse_scene_text(c.text); });
    ASSERT_FALSE(tree.empty()) << c.text;
    EXPECT_EQ(tree[0].pointer, c.pointer) << c.text;
    ASSERT_EQ(text.size(), tree.size());
    for (std::size_t i = 0; i < tree.size(); ++i) {
      EXPECT_EQ(text[i].pointer, tree[i].pointer);
      EXPECT_EQ(text[i].message, tree[i].message);
    }
  }
}

TEST(SceneText, ValidDocumentsTheFastPathDeclinesStillParse) {
  // An escaped key, and a byte order mark, which the tree's parser skips.
  const std::string escaped = std::string(R"({"objects":[{"na\u006de":"liver","stiffness":2,)") +
                              "\"points\":[" + kCube + "]}]}";
  const std::string bom = "\xEF\xBB\xBF" + object_with(kCube);
  for (const std::string& text : {escaped, bom}) {
    EXPECT_FALSE(read_valid_scene_text(text).has_value());
    const SceneSpec spec = parse_scene_text(text);
    ASSERT_EQ(spec.objects.size(), 1u);
    EXPECT_EQ(spec.objects[0].name, "liver");
    EXPECT_EQ(spec.objects[0].parts[0].points.size(), 8u);
  }
}

TEST(SceneText, StoredTextIsTheTreesDump) {
  SceneSpec spec = cube_scene_spec();
  spec.objects[0].parts[0].points[1] = Vec3(0.1, -0.0, 1e-5);
  spec.objects[0].parts[0].points[2] = Vec3(1e300, -123.456, 2.0 / 3.0);
  spec.objects[1].name = "kidney \"left\"";  // escaped as dump() escapes it
  EXPECT_EQ(scene_text(spec), scene_to_json(spec).dump());
  spec.name.clear();  // no name: no field
  spec.objects[1].max_penetration.reset();
  EXPECT_EQ(scene_text(spec), scene_to_json(spec).dump());
}

TEST(SceneText, DegeneratePartIsPointedAtInTheFormTheTextUsed) {
  const std::string flat = "[0,0,0],[1,0,0],[0,1,0],[1,1,0]";
  const std::string shorthand = object_with(flat);
  const std::string parts = R"({"objects":[{"name":"liver","stiffness":2,"parts":[{"points":[)" +
                            std::string(kCube) + "]},{\"points\":[" + flat + "]}]}]}";
  for (const auto& [text, pointer] :
       {std::pair{shorthand, "/objects/0/points"}, std::pair{parts, "/objects/0/parts/1/points"}}) {
    const SceneSpec spec = parse_scene_text(text);
    const std::string& document = text;  // C++17 lambdas cannot capture a structured binding
    const auto errors = validation_errors([&] { (void)build_scene_from_text(spec, document); });
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].pointer, pointer);
    EXPECT_NE(errors[0].message.find("coplanar"), std::string::npos) << errors[0].message;
  }
}

}  // namespace
}  // namespace mirsplan::api

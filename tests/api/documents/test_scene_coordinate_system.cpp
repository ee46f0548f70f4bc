// A scene's coordinate_system: read, stored and summarised when the document
// gives it; a document without it reads and writes exactly as before.
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/resources.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene_spec;
using test::has_error;
using test::validation_errors;

const char* kCube = "[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],[1,1,1]";

std::string document(const std::string& before_objects) {
  return "{" + before_objects + R"("objects":[{"name":"liver","stiffness":2,"points":[)" + kCube +
         "]}]}";
}

TEST(SceneCoordinateSystem, ReadByBothPathsAndWrittenBack) {
  for (const char* frame : {"LPS", "RAS"}) {
    const std::string text = document(std::string(R"("coordinate_system":")") + frame + "\",");
    const std::optional<SceneSpec> fast = read_valid_scene_text(text);
    ASSERT_TRUE(fast.has_value());
    EXPECT_EQ(fast->coordinate_system, frame);
    const SceneSpec tree = parse_scene(parse_json_text(text));
    EXPECT_EQ(tree.coordinate_system, frame);
    EXPECT_EQ(scene_to_json(tree)["coordinate_system"], frame);
    EXPECT_EQ(scene_text(tree), scene_to_json(tree).dump());
    EXPECT_EQ(parse_scene_text(scene_text(tree)).coordinate_system, frame);
    EXPECT_EQ(Scene::build(tree).coordinate_system(), frame);
  }
}

TEST(SceneCoordinateSystem, AbsentIsUnknownAndWritesNothing) {
  const std::string text = document("");
  const SceneSpec spec = parse_scene(parse_json_text(text));
  EXPECT_EQ(spec.coordinate_system, "");
  EXPECT_FALSE(scene_to_json(spec).contains("coordinate_system"));
  EXPECT_EQ(scene_text(spec), R"({"objects":[{"name":"liver","parts":[{"points":[)" +
                                  std::string("[0.0,0.0,0.0],[1.0,0.0,0.0],[0.0,1.0,0.0],") +
                                  "[1.0,1.0,0.0],[0.0,0.0,1.0],[1.0,0.0,1.0],[0.0,1.0,1.0]," +
                                  "[1.0,1.0,1.0]]}],\"stiffness\":2.0}]}");
  const json summary = scene_summary_to_json("sc_1", "t", Scene::build(spec));
  EXPECT_FALSE(summary.contains("coordinate_system"));
}

TEST(SceneCoordinateSystem, TheSummaryNamesItWhenKnown) {
  SceneSpec spec = cube_scene_spec();
  spec.coordinate_system = "RAS";
  EXPECT_EQ(scene_summary_to_json("sc_1", "t", Scene::build(spec))["coordinate_system"], "RAS");
}

TEST(SceneCoordinateSystem, AnythingElseIsAnErrorAtItsPointer) {
  for (const char* value : {R"("LSA")", R"("lps")", R"("unknown")", "1", "null"}) {
    const std::string text = document(std::string(R"("coordinate_system":)") + value + ",");
    EXPECT_FALSE(read_valid_scene_text(text).has_value()) << value;
    const auto errors = validation_errors([&] { (void)parse_scene_text(text); });
    EXPECT_TRUE(has_error(errors, "/coordinate_system", "")) << value;
  }
  const auto errors =
      validation_errors([&] { (void)parse_scene_text(document(R"("coordinate_system":"LSA",)")); });
  EXPECT_TRUE(has_error(errors, "/coordinate_system", "\"LPS\" or \"RAS\""));
}

}  // namespace
}  // namespace mirsplan::api

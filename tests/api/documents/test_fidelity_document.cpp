#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/fidelity.h>

#include "tests/support/api_test_scene.h"
#include "tests/support/mesh_fixture.h"

namespace mirsplan::api {
namespace {

using test::cube_scene;
using test::has_error;
using test::validation_errors;

std::vector<SourceSurface> two_surfaces() {
  SourceSurface box{"liver", testing_support::box_mesh(Vec3(0, 0, 0), Vec3(10, 10, 10))};
  box.mesh.vertices[3] = Vec3(0.1, 1e-17, -123456.789);  // any double comes back as it was
  return {box, {"kidney", testing_support::sphere_mesh(4.0, 1)}};
}

TEST(SourceSurfaces, StoredTextRoundTripsEveryBit) {
  const std::vector<SourceSurface> sources = two_surfaces();
  const std::string text = source_surfaces_text(sources);
  EXPECT_EQ(text.rfind("mirsplan-source-surfaces 1\n", 0), 0u);
  const std::vector<SourceSurface> back = parse_source_surfaces_text(text);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].name, sources[i].name);
    EXPECT_EQ(back[i].mesh.vertices, sources[i].mesh.vertices);
    EXPECT_EQ(back[i].mesh.triangles, sources[i].mesh.triangles);
  }
  EXPECT_TRUE(parse_source_surfaces_text(source_surfaces_text({})).empty());
}

// Names of 0..4 characters: the binary's length runs through every padding.
TEST(SourceSurfaces, EveryPaddingOfTheBase64Decodes) {
  for (const std::string name : {"", "a", "ab", "abc", "abcd"}) {
    const auto back = parse_source_surfaces_text(source_surfaces_text({{name, {}}}));
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].name, name);
  }
}

TEST(SourceSurfaces, CorruptTextIsRefused) {
  const std::string text = source_surfaces_text(two_surfaces());
  EXPECT_THROW(parse_source_surfaces_text("nonsense"), std::runtime_error);
  EXPECT_THROW(parse_source_surfaces_text(text.substr(0, text.size() / 2)), std::runtime_error);
  std::string bad = text;
  bad[40] = '*';
  EXPECT_THROW(parse_source_surfaces_text(bad), std::runtime_error);
  EXPECT_THROW(parse_source_surfaces_text(text + "AAAA"), std::runtime_error);  // trailing bytes
}

TEST(SourceSurfaces, BrowserJsonHasFlatArrays) {
  const json doc = json::parse(source_surfaces_json_text(two_surfaces()));
  ASSERT_EQ(doc["objects"].size(), 2u);
  EXPECT_EQ(doc["objects"][0]["name"], "liver");
  EXPECT_EQ(doc["objects"][0]["vertices"].size(), 24u);   // 8 corners
  EXPECT_EQ(doc["objects"][0]["triangles"].size(), 36u);  // 12 triangles
  EXPECT_EQ(doc["objects"][0]["vertices"][9], 0.1);       // corner 3's x
}

class FidelityPathDocument : public ::testing::Test {
 protected:
  Scene scene = cube_scene();
  std::vector<FieldError> errors_for(const json& doc) {
    return validation_errors([&] { (void)parse_fidelity_path(doc, scene); });
  }
};

TEST_F(FidelityPathDocument, ControlPointsAreSampledAtTheSteps) {
  const FidelityPath path = parse_fidelity_path(
      {{"entry_point", {15, 5, 60}}, {"control_points", {{15, 5, 12}, {25, 5, -5}}}, {"steps", 3}},
      scene);
  ASSERT_EQ(path.tips.size(), 3u);
  EXPECT_EQ(path.tips[1], Vec3(20, 5, 3.5));
  EXPECT_EQ(*path.u[2], 1.0);
  EXPECT_EQ(path.entry_point, Vec3(15, 5, 60));
}

TEST_F(FidelityPathDocument, TipsAreTakenAsGivenWithoutU) {
  const FidelityPath path =
      parse_fidelity_path({{"entry_point", {15, 5, 60}}, {"tips", {{15, 5, 12}}}}, scene);
  ASSERT_EQ(path.tips.size(), 1u);
  EXPECT_FALSE(path.u[0].has_value());
}

TEST_F(FidelityPathDocument, EveryPointMustLieInTheBox) {
  const json box = {{"min", {0, 0, -10}}, {"max", {30, 30, 20}}};
  const auto errors = errors_for({{"entry_point", {15, 5, 60}},
                                  {"control_points", {{15, 5, 12}, {15, 5, 25}, {40, 5, 0}}},
                                  {"bounding_box", box}});
  EXPECT_TRUE(has_error(errors, "/control_points/1", "outside the given bounding box"));
  EXPECT_TRUE(has_error(errors, "/control_points/2", "outside the given bounding box"));
  EXPECT_EQ(errors.size(), 2u);
  // Without a box, the scene's bounds + 10 mm.
  EXPECT_TRUE(has_error(errors_for({{"entry_point", {15, 5, 60}}, {"tips", {{15, 5, 500}}}}),
                        "/tips/0", "outside the default box"));
  EXPECT_TRUE(has_error(errors_for({{"entry_point", {15, 5, 60}},
                                    {"tips", {{15, 5, 12}}},
                                    {"bounding_box", {{"min", {1, 0, 0}}, {"max", {0, 1, 1}}}}}),
                        "/bounding_box/min", "greater than max.x"));
  EXPECT_TRUE(has_error(errors_for({{"entry_point", {15, 5, 60}}, {"plan_id", "pl_1"}}), "/plan_id",
                        "unknown field"));
}

}  // namespace
}  // namespace mirsplan::api

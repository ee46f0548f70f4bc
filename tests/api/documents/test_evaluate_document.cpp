#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/bezier.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene;
using test::has_error;
using test::validation_errors;

class EvaluateDocument : public ::testing::Test {
 protected:
  Scene scene = cube_scene();

  std::vector<FieldError> errors_for(const json& doc) {
    return validation_errors([&] { (void)parse_evaluate_request(doc, scene); });
  }
};

json with_control_points() {
  return {{"entry_point", {15, 5, 60}}, {"control_points", {{15, 5, 12}, {20, 5, 5}, {25, 5, -5}}}};
}

json with_tips() { return {{"entry_point", {15, 5, 60}}, {"tips", {{15, 5, 12}, {25, 5, -5}}}}; }

TEST_F(EvaluateDocument, ControlPointsForm) {
  json doc = with_control_points();
  doc["steps"] = 50;
  doc["probe"] = {{"shape", "capsule"}, {"radius", 1.5}};
  doc["engine"] = "ccd-epa";
  const EvaluateRequest r = parse_evaluate_request(doc, scene);
  EXPECT_FALSE(r.use_tips);
  EXPECT_EQ(r.entry_point, Vec3(15, 5, 60));
  ASSERT_EQ(r.control_points.size(), 3u);
  EXPECT_EQ(r.control_points[1], Vec3(20, 5, 5));
  EXPECT_EQ(r.steps, 50);
  EXPECT_TRUE(r.tips.empty());
  EXPECT_EQ(r.probe.shape, ProbeShape::capsule);
  EXPECT_EQ(r.probe.radius, 1.5);
  EXPECT_EQ(r.engine, "ccd-epa");
}

TEST_F(EvaluateDocument, DefaultsComeFromTheCoreStruct) {
  const EvaluateRequest r = parse_evaluate_request(with_control_points(), scene);
  const EvaluateRequest defaults;
  EXPECT_EQ(r.steps, defaults.steps);
  EXPECT_EQ(r.engine, defaults.engine);
  EXPECT_EQ(r.probe.shape, defaults.probe.shape);
  EXPECT_EQ(r.probe.sides, defaults.probe.sides);
  EXPECT_EQ(r.probe.radius, defaults.probe.radius);
  EXPECT_TRUE(r.trace);
  EXPECT_EQ(r.trace, defaults.trace);
}

TEST_F(EvaluateDocument, TraceIsABoolean) {
  json doc = with_tips();
  doc["trace"] = false;
  EXPECT_FALSE(parse_evaluate_request(doc, scene).trace);
  doc["trace"] = true;
  EXPECT_TRUE(parse_evaluate_request(doc, scene).trace);
  for (const json& bad : {json(0), json("false"), json(nullptr), json::array()}) {
    doc["trace"] = bad;
    const auto errors = errors_for(doc);
    EXPECT_TRUE(has_error(errors, "/trace", "must be true or false")) << bad.dump();
    EXPECT_EQ(errors.size(), 1u);
  }
}

TEST_F(EvaluateDocument, TipsForm) {
  const EvaluateRequest r = parse_evaluate_request(with_tips(), scene);
  EXPECT_TRUE(r.use_tips);
  ASSERT_EQ(r.tips.size(), 2u);
  EXPECT_EQ(r.tips[1], Vec3(25, 5, -5));
  EXPECT_TRUE(r.control_points.empty());
  json one_tip = {{"entry_point", {0, 0, 50}}, {"tips", json::array({json::array({1, 2, 3})})}};
  EXPECT_EQ(parse_evaluate_request(one_tip, scene).tips.size(), 1u);
}

TEST_F(EvaluateDocument, ExactlyOneOfControlPointsAndTips) {
  json both = with_control_points();
  both["tips"] = with_tips()["tips"];
  const auto errors = errors_for(both);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/tips", "not both"));
  json neither = {{"entry_point", {0, 0, 0}}};
  EXPECT_TRUE(
      has_error(errors_for(neither), "", "one of \"control_points\" or \"tips\" is required"));
}

TEST_F(EvaluateDocument, StepsOnlyWithControlPoints) {
  json doc = with_tips();
  doc["steps"] = 10;
  EXPECT_TRUE(has_error(errors_for(doc), "/steps", "only allowed with \"control_points\""));
  doc = with_control_points();
  doc["steps"] = 1;
  EXPECT_TRUE(has_error(errors_for(doc), "/steps", "from 2 to 10000"));
  doc["steps"] = 2.5;
  EXPECT_TRUE(has_error(errors_for(doc), "/steps", "must be an integer"));
}

TEST_F(EvaluateDocument, PointCounts) {
  json doc = with_control_points();
  doc["control_points"] = json::array({json::array({1, 2, 3})});
  EXPECT_TRUE(has_error(errors_for(doc), "/control_points", "1 control points, must be 2 to 16"));
  doc["control_points"] = json::array();
  for (int i = 0; i < kMaxDegree + 2; ++i) doc["control_points"].push_back({i, 0, 0});
  EXPECT_TRUE(has_error(errors_for(doc), "/control_points", "17 control points, must be 2 to 16"));
  doc["control_points"].erase(0);
  EXPECT_EQ(parse_evaluate_request(doc, scene).control_points.size(), 16u);

  json tips = with_tips();
  tips["tips"] = json::array();
  EXPECT_TRUE(has_error(errors_for(tips), "/tips", "0 tips, must be 1 to 100000"));
  tips["tips"] = json::array();
  for (int i = 0; i < 100001; ++i) tips["tips"].push_back({0, 0, i});
  EXPECT_TRUE(has_error(errors_for(tips), "/tips", "100001 tips, must be 1 to 100000"));
}

TEST_F(EvaluateDocument, BadPointsAndFieldsAreReportedWhereTheyAre) {
  json doc = with_tips();
  doc["tips"][1] = {1, 2};
  doc["tips"].push_back({1, nullptr, 3});
  doc["probe"] = {{"sides", 100}};
  doc["engine"] = "nope";
  doc["control_point"] = 1;
  const auto errors = errors_for(doc);
  EXPECT_TRUE(has_error(errors, "/tips/1", "has 2 values"));
  EXPECT_TRUE(has_error(errors, "/tips/2/1", "must be a number"));
  EXPECT_TRUE(has_error(errors, "/probe/sides", "from 3 to 64"));
  EXPECT_TRUE(has_error(errors, "/engine", "unknown engine"));
  EXPECT_TRUE(has_error(errors, "/control_point", "unknown field"));
  EXPECT_EQ(errors.size(), 5u);
  json no_entry = with_tips();
  no_entry.erase("entry_point");
  EXPECT_TRUE(has_error(errors_for(no_entry), "/entry_point", "is required"));
}

TEST_F(EvaluateDocument, EngineMustSupportTheShape) {
  json doc = with_tips();
  doc["engine"] = "reference";
  doc["probe"] = {{"shape", "capsule"}};
  EXPECT_TRUE(has_error(errors_for(doc), "/engine", "does not support the capsule probe"));
}

TEST_F(EvaluateDocument, ExtraFieldsAreAcceptedOnlyWhenNamed) {
  json doc = with_tips();
  doc["scene_id"] = "s1";
  EXPECT_TRUE(has_error(errors_for(doc), "/scene_id", "unknown field"));
  EXPECT_TRUE(parse_evaluate_request(doc, scene, {"scene_id"}).use_tips);
}

TEST_F(EvaluateDocument, ToJsonRoundTripsBothForms) {
  json doc = with_control_points();
  doc["steps"] = 33;
  doc["probe"] = {{"shape", "prism"}, {"sides", 5}, {"radius", 0.7}};
  const EvaluateRequest r = parse_evaluate_request(doc, scene);
  const json out = evaluate_request_to_json(r);
  EXPECT_FALSE(out.contains("tips"));
  const EvaluateRequest back = parse_evaluate_request(parse_json_text(out.dump()), scene);
  EXPECT_FALSE(back.use_tips);
  EXPECT_EQ(back.control_points, r.control_points);
  EXPECT_EQ(back.steps, 33);
  EXPECT_EQ(back.probe.sides, 5);
  EXPECT_EQ(back.probe.radius, 0.7);
  EXPECT_EQ(back.entry_point, r.entry_point);
  EXPECT_EQ(back.engine, r.engine);

  EXPECT_TRUE(back.trace);

  json no_trace = with_tips();
  no_trace["trace"] = false;
  const EvaluateRequest t = parse_evaluate_request(no_trace, scene);
  const json tips_out = evaluate_request_to_json(t);
  EXPECT_EQ(tips_out["trace"], false);
  EXPECT_FALSE(tips_out.contains("control_points"));
  EXPECT_FALSE(tips_out.contains("steps"));
  const EvaluateRequest tips_back = parse_evaluate_request(tips_out, scene);
  EXPECT_TRUE(tips_back.use_tips);
  EXPECT_EQ(tips_back.tips, t.tips);
  EXPECT_FALSE(tips_back.trace);
}

}  // namespace
}  // namespace mirsplan::api

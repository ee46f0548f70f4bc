// optimizer.initial as {"control_points": [...]}: a warm re-plan from a
// previous result. Every rule has its error pointer; the request as run
// round-trips the points.
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene;
using test::has_error;
using test::validation_errors;

const std::string kPoints = "/optimizer/initial/control_points";

// Scene bounds [0,30] x [0,10] x [0,10]; default box [-10,40] x [-10,20] x [-10,20].
// Degree 5 (the default): six points from start to goal.
json warm_request() {
  return {{"entry_point", {15, 5, 60}},
          {"start", {15, 5, 12}},
          {"goal", {25, 5, -5}},
          {"optimizer",
           {{"initial",
             {{"control_points",
               {{15, 5, 12}, {17, 5, 10}, {19, 5, 6}, {21, 5, 2}, {23, 5, -2}, {25, 5, -5}}}}}}}};
}

class PlanWarmStart : public ::testing::Test {
 protected:
  Scene scene = cube_scene();

  std::vector<FieldError> errors_for(const json& doc) {
    return validation_errors([&] { (void)parse_plan_request(doc, scene); });
  }
  // The errors of the warm request with `field` (a JSON pointer) set to `value`.
  std::vector<FieldError> errors_with(const std::string& field, const json& value) {
    json doc = warm_request();
    doc[json::json_pointer(field)] = value;
    return errors_for(doc);
  }
};

TEST_F(PlanWarmStart, ReadsEveryPointInOrder) {
  const PlanRequest r = parse_plan_request(warm_request(), scene);
  const std::vector<Vec3> expected = {Vec3(15, 5, 12), Vec3(17, 5, 10), Vec3(19, 5, 6),
                                      Vec3(21, 5, 2),  Vec3(23, 5, -2), Vec3(25, 5, -5)};
  EXPECT_EQ(r.initial_control_points, expected);
  EXPECT_EQ(r.optimizer.initial, InitialTrajectory::random);  // unused with a warm start
  EXPECT_TRUE(
      parse_plan_request(
          {{"entry_point", {15, 5, 60}}, {"start", {15, 5, 12}}, {"goal", {25, 5, -5}}}, scene)
          .initial_control_points.empty());
}

TEST_F(PlanWarmStart, EndsWithin1e9AreTakenAsStartAndGoalExactly) {
  json doc = warm_request();
  doc["optimizer"]["initial"]["control_points"][0] = {15 + 9e-10, 5, 12 - 9e-10};
  doc["optimizer"]["initial"]["control_points"][5] = {25, 5 + 9e-10, -5};
  const PlanRequest r = parse_plan_request(doc, scene);
  EXPECT_EQ(r.initial_control_points.front(), Vec3(15, 5, 12));
  EXPECT_EQ(r.initial_control_points.back(), Vec3(25, 5, -5));
}

TEST_F(PlanWarmStart, CountMustBeDegreePlusOne) {
  json doc = warm_request();
  doc["optimizer"]["initial"]["control_points"].erase(2);
  auto errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, kPoints, "5 control points, must be degree + 1 = 6"));
  doc = warm_request();
  doc["degree"] = 3;
  EXPECT_TRUE(has_error(errors_for(doc), kPoints, "6 control points, must be degree + 1 = 4"));
  EXPECT_TRUE(has_error(errors_with(kPoints, json::array()), kPoints, "0 control points"));
  EXPECT_TRUE(
      has_error(errors_with(kPoints, json::array({{15, 5, 12}})), kPoints, "1 control points"));
  // A long list is refused by its length, without reading its points.
  errors = errors_with(kPoints, json(std::vector<json>(1000, "x")));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, kPoints, "1000 control points, must be degree + 1 = 6"));
}

TEST_F(PlanWarmStart, DegreeOneTakesJustStartAndGoal) {
  json doc = warm_request();
  doc["degree"] = 1;
  doc["optimizer"]["initial"]["control_points"] = {{15, 5, 12}, {25, 5, -5}};
  EXPECT_EQ(parse_plan_request(doc, scene).initial_control_points.size(), 2u);
}

TEST_F(PlanWarmStart, FirstPointMustEqualStart) {
  const auto errors = errors_with(kPoints + "/0", {15, 5, 11});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, kPoints + "/0",
                        "(15, 5, 11) must equal start (15, 5, 12) (within 1e-9 mm)"));
  EXPECT_TRUE(has_error(errors_with(kPoints + "/0", {15, 5, 12 + 2e-9}), kPoints + "/0",
                        "must equal start"));
}

TEST_F(PlanWarmStart, LastPointMustEqualGoal) {
  const auto errors = errors_with(kPoints + "/5", {25, 5, 0});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, kPoints + "/5", "(25, 5, 0) must equal goal (25, 5, -5)"));
}

TEST_F(PlanWarmStart, InteriorPointsMustLieInsideTheBox) {
  auto errors = errors_with(kPoints + "/2", {19, 5, 20.5});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, kPoints + "/2", "(19, 5, 20.5) is outside the default box"));
  json doc = warm_request();
  doc["bounding_box"] = {{"min", {0, 0, -6}}, {"max", {30, 10, 12}}};
  doc["optimizer"]["initial"]["control_points"][4] = {23, 5, -7};
  errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(
      has_error(errors, kPoints + "/4", "is outside the given bounding box, min (0, 0, -6)"));
  doc["optimizer"]["initial"]["control_points"][4] = {23, 5, -6};  // on the face: inside
  EXPECT_EQ(parse_plan_request(doc, scene).initial_control_points[4], Vec3(23, 5, -6));
}

TEST_F(PlanWarmStart, WrongTypesHaveTheirPointers) {
  EXPECT_TRUE(has_error(errors_with("/optimizer/initial", 3), "/optimizer/initial",
                        "must be \"random\", \"straight\" or {\"control_points\""));
  EXPECT_TRUE(has_error(errors_with("/optimizer/initial", json::array()), "/optimizer/initial",
                        "must be \"random\", \"straight\" or"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/initial", json::object()), kPoints, "is required"));
  EXPECT_TRUE(has_error(errors_with(kPoints, "all of them"), kPoints, "must be an array"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/initial/points", json::array()),
                        "/optimizer/initial/points", "unknown field"));
  EXPECT_TRUE(has_error(errors_with(kPoints + "/2", {19, 5}), kPoints + "/2", "has 2 values"));
  EXPECT_TRUE(has_error(errors_with(kPoints + "/3/1", "5"), kPoints + "/3/1", "must be a number"));
  EXPECT_TRUE(has_error(errors_with(kPoints + "/3/1", std::numeric_limits<double>::infinity()),
                        kPoints + "/3/1", "must be a finite number"));
}

TEST_F(PlanWarmStart, ChecksAgainstAFieldThatFailedAreLeftToItsOwnError) {
  json doc = warm_request();
  doc["degree"] = 99;
  auto errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/degree", "from 1 to 15"));
  doc = warm_request();
  doc.erase("start");
  errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/start", "is required"));
  doc = warm_request();
  doc["bounding_box"] = {{"min", {0, 5, 0}}, {"max", {10, 3, 10}}};
  errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/bounding_box/min", "greater than max.y"));
}

TEST_F(PlanWarmStart, CollectsEveryPointsErrorAtOnce) {
  json doc = warm_request();
  doc["optimizer"]["initial"]["control_points"][0] = {0, 0, 0};
  doc["optimizer"]["initial"]["control_points"][1] = {100, 5, 5};
  doc["optimizer"]["initial"]["control_points"][3] = {21, -50, 2};
  doc["optimizer"]["initial"]["control_points"][5] = {0, 0, 0};
  const auto errors = errors_for(doc);
  EXPECT_EQ(errors.size(), 4u);
  EXPECT_TRUE(has_error(errors, kPoints + "/0", "must equal start"));
  EXPECT_TRUE(has_error(errors, kPoints + "/1", "outside"));
  EXPECT_TRUE(has_error(errors, kPoints + "/3", "outside"));
  EXPECT_TRUE(has_error(errors, kPoints + "/5", "must equal goal"));
}

TEST_F(PlanWarmStart, RequestAsRunRoundTripsThePoints) {
  const PlanRequest r = parse_plan_request(warm_request(), scene);
  const json out = plan_request_to_json(r);
  EXPECT_EQ(out["optimizer"]["initial"], warm_request()["optimizer"]["initial"]);
  for (const json& doc : {out, parse_json_text(out.dump())}) {
    const PlanRequest back = parse_plan_request(doc, scene);
    EXPECT_EQ(back.initial_control_points, r.initial_control_points);
    EXPECT_EQ(back.optimizer.seed, r.optimizer.seed);
    EXPECT_EQ(back.degree, r.degree);
    EXPECT_EQ(plan_request_to_json(back), out);
  }
  // Points that are not short decimals survive the text too.
  json doc = warm_request();
  doc["optimizer"]["initial"]["control_points"][2] = {0.1 + 0.2, 5.0 / 3.0, -1e-300};
  const PlanRequest odd = parse_plan_request(doc, scene);
  EXPECT_EQ(parse_plan_request(parse_json_text(plan_request_to_json(odd).dump()), scene)
                .initial_control_points,
            odd.initial_control_points);
  // Without a warm start, initial stays a name.
  const PlanRequest cold = parse_plan_request(
      {{"entry_point", {15, 5, 60}}, {"start", {15, 5, 12}}, {"goal", {25, 5, -5}}}, scene);
  EXPECT_EQ(plan_request_to_json(cold)["optimizer"]["initial"], "random");
}

}  // namespace
}  // namespace mirsplan::api

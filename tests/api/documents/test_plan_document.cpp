#include <cstdint>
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

// Scene bounds [0,30] x [0,10] x [0,10]; default box [-10,40] x [-10,20] x [-10,20].
json minimal_request() {
  return {{"entry_point", {15, 5, 60}}, {"start", {15, 5, 12}}, {"goal", {25, 5, -5}}};
}

class PlanDocument : public ::testing::Test {
 protected:
  Scene scene = cube_scene();

  std::vector<FieldError> errors_for(const json& doc, const std::vector<std::string>& extra = {}) {
    return validation_errors([&] { (void)parse_plan_request(doc, scene, extra); });
  }
  // The errors of the minimal request with `field` (a JSON pointer) set to `value`.
  std::vector<FieldError> errors_with(const std::string& field, const json& value) {
    json doc = minimal_request();
    doc[json::json_pointer(field)] = value;
    return errors_for(doc);
  }
};

void expect_same_request(const PlanRequest& a, const PlanRequest& b) {
  EXPECT_EQ(a.entry_point, b.entry_point);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.degree, b.degree);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.bounding_box.min, b.bounding_box.min);
  EXPECT_EQ(a.bounding_box.max, b.bounding_box.max);
  EXPECT_EQ(a.probe.shape, b.probe.shape);
  EXPECT_EQ(a.probe.sides, b.probe.sides);
  EXPECT_EQ(a.probe.radius, b.probe.radius);
  EXPECT_EQ(a.optimizer.method, b.optimizer.method);
  EXPECT_EQ(a.optimizer.initial, b.optimizer.initial);
  EXPECT_EQ(a.optimizer.seed, b.optimizer.seed);
  EXPECT_EQ(a.optimizer.max_evaluations, b.optimizer.max_evaluations);
  EXPECT_EQ(a.optimizer.restarts, b.optimizer.restarts);
  EXPECT_EQ(a.optimizer.tolerance, b.optimizer.tolerance);
  EXPECT_EQ(a.optimizer.time_limit_ms, b.optimizer.time_limit_ms);
  EXPECT_EQ(a.engine, b.engine);
  EXPECT_EQ(a.terms.safety_margin, b.terms.safety_margin);
  EXPECT_EQ(a.terms.length_weight, b.terms.length_weight);
}

TEST_F(PlanDocument, MinimalRequestGetsTheCoreDefaults) {
  const PlanRequest r = parse_plan_request(minimal_request(), scene);
  const PlanRequest defaults;
  EXPECT_EQ(r.entry_point, Vec3(15, 5, 60));
  EXPECT_EQ(r.start, Vec3(15, 5, 12));
  EXPECT_EQ(r.goal, Vec3(25, 5, -5));
  EXPECT_EQ(r.degree, defaults.degree);
  EXPECT_EQ(r.steps, defaults.steps);
  EXPECT_EQ(r.probe.shape, defaults.probe.shape);
  EXPECT_EQ(r.probe.sides, defaults.probe.sides);
  EXPECT_EQ(r.probe.radius, defaults.probe.radius);
  EXPECT_EQ(r.optimizer.method, defaults.optimizer.method);
  EXPECT_EQ(r.optimizer.initial, defaults.optimizer.initial);
  EXPECT_EQ(r.optimizer.seed, defaults.optimizer.seed);
  EXPECT_EQ(r.optimizer.max_evaluations, defaults.optimizer.max_evaluations);
  EXPECT_EQ(r.optimizer.restarts, defaults.optimizer.restarts);
  EXPECT_EQ(r.optimizer.tolerance, defaults.optimizer.tolerance);
  EXPECT_FALSE(r.optimizer.time_limit_ms.has_value());
  EXPECT_EQ(r.engine, defaults.engine);
}

TEST_F(PlanDocument, DefaultBoxIsTheSceneBoundsPlusTenMillimetres) {
  const PlanRequest r = parse_plan_request(minimal_request(), scene);
  EXPECT_EQ(r.bounding_box.min, Vec3(-10, -10, -10));
  EXPECT_EQ(r.bounding_box.max, Vec3(40, 20, 20));
  EXPECT_EQ(r.bounding_box.min, scene.bounds().grown(kDefaultBoxMargin).min);
}

TEST_F(PlanDocument, ReadsEveryField) {
  json doc = minimal_request();
  doc["degree"] = 7;
  doc["steps"] = 150;
  doc["bounding_box"] = {{"min", {-1, -2, -20}}, {"max", {31, 12, 13}}};
  doc["probe"] = {{"shape", "prism"}, {"sides", 6}, {"radius", 1.25}};
  doc["optimizer"] = {{"method", "nelder-mead"}, {"initial", "straight"}, {"seed", 42},
                      {"max_evaluations", 500},  {"restarts", 0},         {"tolerance", 0.5},
                      {"time_limit_ms", 2500.5}};
  doc["engine"] = "ccd-epa";
  const PlanRequest r = parse_plan_request(doc, scene);
  EXPECT_EQ(r.degree, 7);
  EXPECT_EQ(r.steps, 150);
  EXPECT_EQ(r.bounding_box.min, Vec3(-1, -2, -20));
  EXPECT_EQ(r.bounding_box.max, Vec3(31, 12, 13));
  EXPECT_EQ(r.probe.shape, ProbeShape::prism);
  EXPECT_EQ(r.probe.sides, 6);
  EXPECT_EQ(r.probe.radius, 1.25);
  EXPECT_EQ(r.optimizer.initial, InitialTrajectory::straight);
  EXPECT_EQ(r.optimizer.seed, 42u);
  EXPECT_EQ(r.optimizer.max_evaluations, 500);
  EXPECT_EQ(r.optimizer.restarts, 0);
  EXPECT_EQ(r.optimizer.tolerance, 0.5);
  EXPECT_EQ(r.optimizer.time_limit_ms, 2500.5);
  EXPECT_EQ(r.engine, "ccd-epa");
}

TEST_F(PlanDocument, RequiredPointsAreAllReported) {
  const auto errors = errors_for(json::object());
  EXPECT_TRUE(has_error(errors, "/entry_point", "is required"));
  EXPECT_TRUE(has_error(errors, "/start", "is required"));
  EXPECT_TRUE(has_error(errors, "/goal", "is required"));
  EXPECT_EQ(errors.size(), 3u);
  EXPECT_TRUE(has_error(errors_for(json::array()), "", "must be an object"));
  EXPECT_TRUE(has_error(errors_with("/start", {1, 2}), "/start", "has 2 values"));
  EXPECT_TRUE(
      has_error(errors_with("/entry_point", {1, "2", 3}), "/entry_point/1", "must be a number"));
}

TEST_F(PlanDocument, DegreeRange) {
  EXPECT_TRUE(has_error(errors_with("/degree", 0), "/degree", "from 1 to 15"));
  EXPECT_TRUE(has_error(errors_with("/degree", kMaxDegree + 1), "/degree", "from 1 to 15"));
  EXPECT_TRUE(has_error(errors_with("/degree", 5.5), "/degree", "must be an integer"));
  EXPECT_TRUE(has_error(errors_with("/degree", true), "/degree", "must be an integer"));
  EXPECT_TRUE(has_error(errors_with("/degree", "5"), "/degree", "must be an integer"));
  json doc = minimal_request();
  doc["degree"] = kMinDegree;
  EXPECT_EQ(parse_plan_request(doc, scene).degree, 1);
  doc["degree"] = 15.0;  // an integral number is an integer, however it is written
  EXPECT_EQ(parse_plan_request(doc, scene).degree, 15);
}

TEST_F(PlanDocument, StepsRange) {
  EXPECT_TRUE(has_error(errors_with("/steps", 1), "/steps", "from 2 to 10000"));
  EXPECT_TRUE(has_error(errors_with("/steps", 10001), "/steps", "from 2 to 10000"));
  EXPECT_TRUE(has_error(errors_with("/steps", 1e30), "/steps", "from 2 to 10000"));
  EXPECT_TRUE(has_error(errors_with("/steps", nullptr), "/steps", "must be an integer"));
  json doc = minimal_request();
  doc["steps"] = 2;
  EXPECT_EQ(parse_plan_request(doc, scene).steps, 2);
}

TEST_F(PlanDocument, ProbeRules) {
  EXPECT_TRUE(has_error(errors_with("/probe/sides", 2), "/probe/sides", "from 3 to 64"));
  EXPECT_TRUE(has_error(errors_with("/probe/sides", ProbeSpec::kMaxSides + 1), "/probe/sides",
                        "from 3 to 64"));
  EXPECT_TRUE(has_error(errors_with("/probe/radius", 0), "/probe/radius", "greater than 0"));
  EXPECT_TRUE(has_error(errors_with("/probe/radius", -2), "/probe/radius", "greater than 0"));
  EXPECT_TRUE(has_error(errors_with("/probe/radius", 100.5), "/probe/radius", "at most 100"));
  EXPECT_TRUE(has_error(errors_with("/probe/shape", "cube"), "/probe/shape",
                        "\"prism\", \"cylinder\", \"capsule\""));
  EXPECT_TRUE(has_error(errors_with("/probe", "prism"), "/probe", "must be an object"));
  json doc = minimal_request();
  doc["probe"] = {{"radius", 100}};
  EXPECT_EQ(parse_plan_request(doc, scene).probe.radius, 100.0);
}

TEST_F(PlanDocument, SidesOnlyForAPrism) {
  json doc = minimal_request();
  doc["probe"] = {{"shape", "cylinder"}, {"sides", 8}};
  EXPECT_TRUE(has_error(errors_for(doc), "/probe/sides", "only a prism"));
  doc["probe"] = {{"shape", "capsule"}, {"sides", 8}};
  EXPECT_TRUE(has_error(errors_for(doc), "/probe/sides", "capsule"));
  doc["probe"] = {{"shape", "capsule"}, {"radius", 3}};
  const PlanRequest r = parse_plan_request(doc, scene);
  EXPECT_EQ(r.probe.shape, ProbeShape::capsule);
  EXPECT_EQ(r.probe.radius, 3.0);
}

TEST_F(PlanDocument, OptimizerRules) {
  EXPECT_TRUE(has_error(errors_with("/optimizer/method", "simplex"), "/optimizer/method",
                        "\"multistart\", \"nelder-mead\""));
  EXPECT_TRUE(has_error(errors_with("/optimizer/initial", "curved"), "/optimizer/initial",
                        "\"random\", \"straight\""));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/seed", -1), "/optimizer/seed", "non-negative integer"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/seed", 1.5), "/optimizer/seed", "non-negative integer"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/seed", "1"), "/optimizer/seed", "non-negative integer"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/seed", 1.9e19), "/optimizer/seed", "non-negative integer"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/max_evaluations", 0), "/optimizer/max_evaluations",
                        "from 1 to 10000000"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/max_evaluations", 10000001),
                        "/optimizer/max_evaluations", "from 1 to 10000000"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/max_evaluations", 10.5),
                        "/optimizer/max_evaluations", "must be an integer"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/restarts", -1), "/optimizer/restarts", "from 0 to 1000"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/restarts", 1001), "/optimizer/restarts", "from 0 to 1000"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/tolerance", 0), "/optimizer/tolerance", "greater than 0"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/tolerance", false), "/optimizer/tolerance",
                        "must be a number"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/time_limit_ms", 0), "/optimizer/time_limit_ms",
                        "greater than 0"));
  EXPECT_TRUE(has_error(errors_with("/optimizer/time_limit_ms", -5), "/optimizer/time_limit_ms",
                        "greater than 0"));
}

TEST_F(PlanDocument, OptionalObjectiveTermsAreOffByDefaultAndNonNegative) {
  const PlanRequest plain = parse_plan_request(minimal_request(), scene);
  EXPECT_EQ(plain.terms.safety_margin, 0.0);
  EXPECT_EQ(plain.terms.length_weight, 0.0);
  EXPECT_FALSE(plan_request_to_json(plain).contains("safety_margin"));
  EXPECT_FALSE(plan_request_to_json(plain).contains("length_weight"));
  json doc = minimal_request();
  doc["safety_margin"] = 2.5;
  doc["length_weight"] = 0.125;
  const PlanRequest r = parse_plan_request(doc, scene);
  EXPECT_EQ(r.terms.safety_margin, 2.5);
  EXPECT_EQ(r.terms.length_weight, 0.125);
  const json out = plan_request_to_json(r);
  EXPECT_EQ(out["safety_margin"], 2.5);
  EXPECT_EQ(out["length_weight"], 0.125);
  expect_same_request(parse_plan_request(out, scene), r);
  EXPECT_TRUE(has_error(errors_with("/safety_margin", -0.5), "/safety_margin", "at least 0"));
  EXPECT_TRUE(has_error(errors_with("/length_weight", "1"), "/length_weight", "must be a number"));
  EXPECT_TRUE(has_error(errors_with("/length_weight", -1), "/length_weight", "at least 0"));
}

TEST_F(PlanDocument, SeedTakesTheWholeUnsignedRange) {
  json doc = minimal_request();
  doc["optimizer"] = {{"seed", UINT64_MAX}};
  EXPECT_EQ(parse_plan_request(doc, scene).optimizer.seed, UINT64_MAX);
  const json from_text =
      parse_json_text(R"({"entry_point": [0,0,0], "start": [1,1,1], "goal": [2,2,2],
                          "optimizer": {"seed": 18446744073709551615}})");
  EXPECT_EQ(parse_plan_request(from_text, scene).optimizer.seed, UINT64_MAX);
  doc["optimizer"] = {{"seed", 0}};
  EXPECT_EQ(parse_plan_request(doc, scene).optimizer.seed, 0u);
}

TEST_F(PlanDocument, EngineMustBeKnownAndSupportTheShape) {
  const auto unknown = errors_with("/engine", "fast");
  EXPECT_TRUE(has_error(unknown, "/engine", "unknown engine"));
  EXPECT_TRUE(has_error(unknown, "/engine", "\"exact\""));
  EXPECT_TRUE(has_error(errors_with("/engine", 3), "/engine", "must be a string"));
  json doc = minimal_request();
  doc["engine"] = "reference";
  doc["probe"] = {{"shape", "cylinder"}};
  const auto errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/engine", "does not support the cylinder probe"));
  doc["probe"] = {{"shape", "prism"}};
  EXPECT_EQ(parse_plan_request(doc, scene).engine, "reference");
}

TEST_F(PlanDocument, BoundingBoxRules) {
  json doc = minimal_request();
  doc["bounding_box"] = {{"min", {0, 0, 0}}};
  EXPECT_TRUE(has_error(errors_for(doc), "/bounding_box/max", "is required"));
  doc["bounding_box"] = {{"min", {0, 5, 0}}, {"max", {10, 3, 10}}};
  const auto reversed = errors_for(doc);
  EXPECT_TRUE(has_error(reversed, "/bounding_box/min", "min.y (5) is greater than max.y (3)"));
  EXPECT_EQ(reversed.size(), 1u);  // no start/goal check against a box that is not one
  doc["bounding_box"] = {{"min", {0, 0, 0}},
                         {"max", {10, 10, std::numeric_limits<double>::infinity()}}};
  EXPECT_TRUE(has_error(errors_for(doc), "/bounding_box/max/2", "must be a finite number"));
  doc["bounding_box"] = {{"min", {-50, -50, -50}}, {"max", {50, 50, 50}}, {"mid", {0, 0, 0}}};
  EXPECT_TRUE(has_error(errors_for(doc), "/bounding_box/mid", "unknown field"));
  doc["bounding_box"] = json::array();
  EXPECT_TRUE(has_error(errors_for(doc), "/bounding_box", "must be an object"));
}

TEST_F(PlanDocument, StartAndGoalMustLieInsideTheGivenBox) {
  json doc = minimal_request();
  doc["bounding_box"] = {{"min", {0, 0, 0}}, {"max", {30, 10, 11}}};
  doc["goal"] = {25, 5, 5};
  const auto errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/start", "(15, 5, 12) is outside the given bounding box"));
  doc["start"] = {15, 5, 11};  // on the face: inside
  EXPECT_NO_THROW(parse_plan_request(doc, scene));
}

TEST_F(PlanDocument, StartAndGoalMustLieInsideTheDefaultBox) {
  json doc = minimal_request();
  doc["goal"] = {25, 5, -10.5};
  const auto errors = errors_for(doc);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/goal", "the default box (scene bounds + 10 mm)"));
  EXPECT_TRUE(has_error(errors, "/goal", "min (-10, -10, -10), max (40, 20, 20)"));
}

TEST_F(PlanDocument, UnknownFieldsAnywhereAreErrors) {
  json doc = minimal_request();
  doc["degre"] = 4;
  doc["probe"] = {{"radius", 2}, {"colour", "blue"}};
  doc["optimizer"] = {{"sed", 3}};
  const auto errors = errors_for(doc);
  EXPECT_TRUE(has_error(errors, "/degre", "unknown field"));
  EXPECT_TRUE(has_error(errors, "/probe/colour", "unknown field"));
  EXPECT_TRUE(has_error(errors, "/optimizer/sed", "unknown field"));
  EXPECT_EQ(errors.size(), 3u);
}

TEST_F(PlanDocument, ExtraFieldsAreAcceptedOnlyWhenNamed) {
  json doc = minimal_request();
  doc["scene_id"] = "abc";
  EXPECT_TRUE(has_error(errors_for(doc), "/scene_id", "unknown field"));
  const PlanRequest r = parse_plan_request(doc, scene, {"scene_id"});
  EXPECT_EQ(r.start, Vec3(15, 5, 12));
}

TEST_F(PlanDocument, CollectsAllErrorsAtOnce) {
  json doc = minimal_request();
  doc["degree"] = 5.5;
  doc["steps"] = 0;
  doc["probe"] = {{"shape", "cylinder"}, {"sides", 6}, {"radius", 0}};
  doc["optimizer"] = {{"method", "x"}, {"restarts", 2000}};
  doc["goal"] = {500, 0, 0};
  const auto errors = errors_for(doc);
  EXPECT_TRUE(has_error(errors, "/degree", "must be an integer"));
  EXPECT_TRUE(has_error(errors, "/steps", "from 2"));
  EXPECT_TRUE(has_error(errors, "/probe/sides", "only a prism"));
  EXPECT_TRUE(has_error(errors, "/probe/radius", "greater than 0"));
  EXPECT_TRUE(has_error(errors, "/optimizer/method", "unknown method"));
  EXPECT_TRUE(has_error(errors, "/optimizer/restarts", "from 0 to 1000"));
  EXPECT_TRUE(has_error(errors, "/goal", "outside"));
  EXPECT_EQ(errors.size(), 7u);
}

TEST_F(PlanDocument, OverflowingNumberInTextIsNotFinite) {
  EXPECT_TRUE(has_error(
      validation_errors([] { (void)parse_json_text(R"({"optimizer": {"tolerance": 1e400}})"); }),
      "/optimizer/tolerance", "must be a finite number"));
  EXPECT_TRUE(has_error(errors_with("/start/0", std::numeric_limits<double>::infinity()),
                        "/start/0", "must be a finite number"));
}

TEST_F(PlanDocument, ToJsonWritesEveryFieldAndRoundTrips) {
  json doc = minimal_request();
  doc["probe"] = {{"shape", "cylinder"}, {"radius", 0.1 + 0.2}};
  doc["optimizer"] = {{"seed", UINT64_MAX - 1}, {"time_limit_ms", 1234.5}, {"initial", "straight"}};
  doc["engine"] = "ccd-mpr";
  const PlanRequest r = parse_plan_request(doc, scene);
  const json out = plan_request_to_json(r);
  for (const char* field : {"entry_point", "start", "goal", "degree", "steps", "bounding_box",
                            "probe", "optimizer", "engine"}) {
    EXPECT_TRUE(out.contains(field)) << field;
  }
  EXPECT_EQ(out.size(), 9u);
  EXPECT_FALSE(out["probe"].contains("sides"));
  EXPECT_EQ(out["bounding_box"]["min"], json({-10, -10, -10}));
  EXPECT_EQ(out["optimizer"]["time_limit_ms"], 1234.5);
  EXPECT_EQ(out["optimizer"]["max_evaluations"], PlanRequest().optimizer.max_evaluations);
  expect_same_request(parse_plan_request(out, scene), r);
  expect_same_request(parse_plan_request(parse_json_text(out.dump()), scene), r);
}

TEST_F(PlanDocument, DefaultRequestRoundTripsWithSidesAndWithoutTimeLimit) {
  const PlanRequest r = parse_plan_request(minimal_request(), scene);
  const json out = plan_request_to_json(r);
  EXPECT_EQ(out["probe"]["sides"], ProbeSpec().sides);
  EXPECT_EQ(out["probe"]["shape"], "prism");
  EXPECT_FALSE(out["optimizer"].contains("time_limit_ms"));
  EXPECT_EQ(out["optimizer"]["initial"], "random");
  EXPECT_EQ(out["engine"], "exact");
  expect_same_request(parse_plan_request(parse_json_text(out.dump()), scene), r);
}

}  // namespace
}  // namespace mirsplan::api

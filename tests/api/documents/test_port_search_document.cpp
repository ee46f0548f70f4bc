#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene;
using test::has_error;
using test::validation_errors;

// Scene bounds [0,30] x [0,10] x [0,10]; default box [-10,40] x [-10,20] x [-10,20].
json minimal_request() {
  return {{"goal", {15, 5, 5}}, {"candidates", {{"points", {{15, 5, 18}, {0, 0, 18}}}}}};
}

// The square [0.5,29.5] x [0.5,9.5] in the plane z = 18 (outward +z): inside
// 6 x 2 cubes of 5 mm.
json square_surface() {
  return {{"vertices", {{0.5, 0.5, 18}, {29.5, 0.5, 18}, {29.5, 9.5, 18}, {0.5, 9.5, 18}}},
          {"triangles", {{0, 1, 2}, {0, 2, 3}}}};
}

class PortSearchDocument : public ::testing::Test {
 protected:
  Scene scene = cube_scene();

  std::vector<FieldError> errors_for(const json& doc) {
    return validation_errors([&] { (void)parse_port_search_request(doc, scene); });
  }
  std::vector<FieldError> errors_with(const std::string& field, const json& value) {
    json doc = minimal_request();
    doc[json::json_pointer(field)] = value;
    return errors_for(doc);
  }
};

TEST_F(PortSearchDocument, MinimalRequestGetsTheDefaults) {
  const PortSearchRequest r = parse_port_search_request(minimal_request(), scene);
  EXPECT_EQ(r.goal, Vec3(15, 5, 5));
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[1].entry_point, Vec3(0, 0, 18));
  EXPECT_FALSE(r.candidates[0].normal);
  EXPECT_EQ(r.start_depth, 15.0);
  EXPECT_EQ(r.max_angle, 60.0);
  EXPECT_EQ(r.max_length, 300.0);
  EXPECT_EQ(r.top, 5);
  EXPECT_TRUE(r.prune);
  // The plan settings are a plan request's defaults.
  const PlanRequest plain = parse_plan_request(
      {{"entry_point", {15, 5, 18}}, {"start", {15, 5, 10}}, {"goal", {15, 5, 5}}}, scene);
  EXPECT_EQ(r.plan.degree, plain.degree);
  EXPECT_EQ(r.plan.steps, plain.steps);
  EXPECT_EQ(r.plan.bounding_box.min, plain.bounding_box.min);
  EXPECT_EQ(r.plan.bounding_box.max, plain.bounding_box.max);
  EXPECT_EQ(r.plan.optimizer.method, plain.optimizer.method);
  EXPECT_EQ(r.plan.engine, plain.engine);
  EXPECT_EQ(r.plan.goal, r.goal);
}

TEST_F(PortSearchDocument, ReadsEveryField) {
  json doc = minimal_request();
  doc["candidates"]["normals"] = {{0, 0, 2}, {0, 3, 4}};
  doc["start_depth"] = 4;
  doc["max_angle"] = 45.5;
  doc["max_length"] = 120;
  doc["top"] = 2;
  doc["prune"] = false;
  doc["degree"] = 3;
  doc["steps"] = 40;
  doc["bounding_box"] = {{"min", {-5, -5, -5}}, {"max", {35, 15, 25}}};
  doc["probe"] = {{"shape", "cylinder"}, {"radius", 1.5}};
  doc["optimizer"] = {{"seed", 9}, {"max_evaluations", 700}, {"initial", "straight"}};
  doc["safety_margin"] = 2;
  doc["length_weight"] = 0.1;
  const PortSearchRequest r = parse_port_search_request(doc, scene);
  EXPECT_EQ(*r.candidates[0].normal, Vec3(0, 0, 1));
  EXPECT_EQ(*r.candidates[1].normal, Vec3(0, 0.6, 0.8));
  // Huge and tiny normals are directions too: no overflow to [0, 0, 0].
  doc["candidates"]["normals"] = {{1e200, 0, 0}, {0, -1e-200, 0}};
  const PortSearchRequest extreme = parse_port_search_request(doc, scene);
  EXPECT_EQ(*extreme.candidates[0].normal, Vec3(1, 0, 0));
  EXPECT_EQ(*extreme.candidates[1].normal, Vec3(0, -1, 0));
  EXPECT_EQ(r.start_depth, 4.0);
  EXPECT_EQ(r.max_angle, 45.5);
  EXPECT_EQ(r.max_length, 120.0);
  EXPECT_EQ(r.top, 2);
  EXPECT_FALSE(r.prune);
  EXPECT_EQ(r.plan.degree, 3);
  EXPECT_EQ(r.plan.steps, 40);
  EXPECT_EQ(r.plan.bounding_box.max, Vec3(35, 15, 25));
  EXPECT_EQ(r.plan.probe.shape, ProbeShape::cylinder);
  EXPECT_EQ(r.plan.optimizer.seed, 9u);
  EXPECT_EQ(r.plan.optimizer.max_evaluations, 700);
  EXPECT_EQ(r.plan.optimizer.initial, InitialTrajectory::straight);
  EXPECT_EQ(r.plan.terms.safety_margin, 2.0);
  EXPECT_EQ(r.plan.terms.length_weight, 0.1);
}

TEST_F(PortSearchDocument, ASurfaceIsSampledAtItsSpacingWithinTheRegion) {
  json doc = minimal_request();
  doc["candidates"] = {{"surface", square_surface()}, {"spacing", 5}};
  PortSearchRequest r = parse_port_search_request(doc, scene);
  ASSERT_EQ(r.candidates.size(), 12u);  // 6 x 2 cubes of 5 mm
  for (const PortCandidate& c : r.candidates) {
    EXPECT_EQ(c.entry_point.z(), 18.0);
    EXPECT_NEAR((*c.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  }
  doc["candidates"]["near"] = {15, 5, 18};
  doc["candidates"]["radius"] = 6;
  r = parse_port_search_request(doc, scene);
  EXPECT_FALSE(r.candidates.empty());
  EXPECT_LT(r.candidates.size(), 12u);
  for (const PortCandidate& c : r.candidates)
    EXPECT_LE((c.entry_point - Vec3(15, 5, 18)).norm(), 6.0);
}

// The server stores the request as run and parses it again on each attempt:
// that must give the same request, bit for bit, sampled surface included.
TEST_F(PortSearchDocument, TheRequestAsRunReadsBackUnchanged) {
  json doc = minimal_request();
  doc["candidates"] = {{"surface", square_surface()}, {"spacing", 5}};
  doc["start_depth"] = 4;
  doc["top"] = 3;
  doc["prune"] = false;
  doc["probe"] = {{"shape", "cylinder"}, {"radius", 1.5}};
  doc["optimizer"] = {{"seed", 9}, {"max_evaluations", 700}};
  doc["length_weight"] = 0.1;
  const PortSearchRequest r = parse_port_search_request(doc, scene);
  const json stored = port_search_request_to_json(r);
  EXPECT_FALSE(stored.contains("entry_point"));
  EXPECT_FALSE(stored.contains("start"));
  EXPECT_FALSE(stored["candidates"].contains("surface"));
  EXPECT_EQ(stored["candidates"]["points"].size(), 12u);
  const PortSearchRequest back = parse_port_search_request(stored, scene);
  ASSERT_EQ(back.candidates.size(), r.candidates.size());
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    EXPECT_EQ(back.candidates[i].entry_point, r.candidates[i].entry_point);
    ASSERT_TRUE(back.candidates[i].normal);
    EXPECT_EQ(*back.candidates[i].normal, *r.candidates[i].normal) << i;
  }
  EXPECT_EQ(port_search_request_to_json(back), stored);
  EXPECT_EQ(back.goal, r.goal);
  EXPECT_EQ(back.start_depth, 4.0);
  EXPECT_EQ(back.top, 3);
  EXPECT_FALSE(back.prune);
  EXPECT_EQ(back.plan.probe.radius, 1.5);
  EXPECT_EQ(back.plan.optimizer.seed, 9u);
  EXPECT_EQ(back.plan.terms.length_weight, 0.1);
  // Without normals, none come back.
  const json plain =
      port_search_request_to_json(parse_port_search_request(minimal_request(), scene));
  EXPECT_FALSE(plain["candidates"].contains("normals"));
  EXPECT_EQ(plain["candidates"]["points"], minimal_request()["candidates"]["points"]);
}

TEST_F(PortSearchDocument, EveryBadFieldIsNamed) {
  auto errors = errors_for(json::object());
  EXPECT_TRUE(has_error(errors, "/goal", "is required"));
  EXPECT_TRUE(has_error(errors, "/candidates", "is required"));
  EXPECT_EQ(errors.size(), 2u);
  EXPECT_TRUE(has_error(errors_with("/colour", 1), "/colour", "unknown"));
  EXPECT_TRUE(has_error(errors_with("/goal", {15, 5, 50}), "/goal", "outside the default box"));
  EXPECT_TRUE(has_error(errors_with("/candidates", json::object()), "/candidates", "either"));
  EXPECT_TRUE(
      has_error(errors_with("/candidates/surface", square_surface()), "/candidates", "either"));
  EXPECT_TRUE(
      has_error(errors_with("/candidates/spacing", 5), "/candidates/spacing", "belongs to a"));
  EXPECT_TRUE(has_error(errors_with("/candidates/points/1", {1, 2, "x"}), "/candidates/points/1/2",
                        "must be a number"));
  EXPECT_TRUE(has_error(errors_with("/candidates/points", json::array()), "/candidates/points",
                        "0 points"));
  EXPECT_TRUE(has_error(errors_with("/candidates/normals", {{0, 0, 1}}), "/candidates/normals",
                        "1 normals for 2 points"));
  EXPECT_TRUE(has_error(errors_with("/candidates/normals", {{0, 0, 1}, {0, 0, 0}}),
                        "/candidates/normals/1", "must not be [0, 0, 0]"));
  EXPECT_TRUE(has_error(errors_with("/start_depth", -1), "/start_depth", ""));
  EXPECT_TRUE(has_error(errors_with("/max_angle", 181), "/max_angle", ""));
  EXPECT_TRUE(has_error(errors_with("/max_length", 0), "/max_length", ""));
  EXPECT_TRUE(has_error(errors_with("/top", 0), "/top", "from 1 to 100"));
  EXPECT_TRUE(has_error(errors_with("/top", 101), "/top", "from 1 to 100"));
  EXPECT_TRUE(has_error(errors_with("/prune", "yes"), "/prune", "true or false"));
  EXPECT_TRUE(has_error(errors_with("/degree", 0), "/degree", "from 1 to 15"));
  EXPECT_TRUE(
      has_error(errors_with("/optimizer/initial", {{"control_points", {{1, 1, 1}, {15, 5, 5}}}}),
                "/optimizer/initial", "own start"));
}

TEST_F(PortSearchDocument, EveryBadSurfaceFieldIsNamed) {
  const auto with_surface = [&](const json& surface, const json& extra = json::object()) {
    json doc = minimal_request();
    doc["candidates"] = {{"surface", surface}};
    doc["candidates"].update(extra);
    return errors_for(doc);
  };
  json bad = square_surface();
  bad["triangles"][0] = {0, 1, 4};
  EXPECT_TRUE(has_error(with_surface(bad), "/candidates/surface/triangles/0/2", "from 0 to 3"));
  bad = square_surface();
  bad["triangles"][1] = {0, 1};
  EXPECT_TRUE(
      has_error(with_surface(bad), "/candidates/surface/triangles/1", "three vertex indices"));
  bad = square_surface();
  bad.erase("vertices");
  EXPECT_TRUE(has_error(with_surface(bad), "/candidates/surface/vertices", "is required"));
  EXPECT_TRUE(
      has_error(with_surface(square_surface(), {{"spacing", 0.5}}), "/candidates/spacing", ""));
  EXPECT_TRUE(has_error(with_surface(square_surface(), {{"near", {1, 1, 18}}}), "/candidates/near",
                        "needs \"radius\""));
  EXPECT_TRUE(has_error(with_surface(square_surface(), {{"radius", 5}}), "/candidates/radius",
                        "needs \"near\""));
  EXPECT_TRUE(has_error(with_surface(square_surface(), {{"near", {100, 100, 100}}, {"radius", 5}}),
                        "/candidates", "no point within radius 5 mm"));
  EXPECT_TRUE(has_error(with_surface(square_surface(), {{"normals", {{0, 0, 1}}}}),
                        "/candidates/normals", "come from its triangles"));
}

TEST_F(PortSearchDocument, TheAnswerRanksPortsAndReproducesEachPlan) {
  json doc = minimal_request();
  doc["candidates"]["points"] = {{15, 5, 18}, {5, 5, 18}, {15, 5, 100}, {15, 5, 19}};
  doc["candidates"]["normals"] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
  doc["start_depth"] = 4;
  doc["degree"] = 2;
  doc["steps"] = 10;
  doc["optimizer"] = {{"max_evaluations", 100}};
  const PortSearchRequest request = parse_port_search_request(doc, scene);
  const PortSearchResult result = search_ports(scene, request);
  const json answer = port_search_result_to_json(result, request, scene);
  EXPECT_EQ(answer["status"], "succeeded");
  EXPECT_EQ(answer["counts"]["candidates"], 4);
  // (15, 5, 100) is outside the box's z max of 20 for its start: "box"; the
  // last has a normal at 90 degrees to the way in: "angle".
  EXPECT_EQ(answer["counts"]["rejected"]["box"], 1);
  EXPECT_EQ(answer["counts"]["rejected"]["angle"], 1);
  EXPECT_EQ(answer["candidates"][2]["outcome"], "box");
  EXPECT_EQ(answer["candidates"][3]["outcome"], "angle");
  EXPECT_NEAR(answer["candidates"][3]["angle"].get<double>(), 90.0, 1e-12);
  EXPECT_EQ(answer["candidates"][0]["outcome"], "planned");
  ASSERT_EQ(answer["ports"].size(), 2u);
  for (const json& port : answer["ports"]) {
    const int i = port["candidate"];
    EXPECT_EQ(port["entry_point"], answer["candidates"][i]["entry_point"]);
    EXPECT_EQ(port["cost"], answer["candidates"][i]["cost"]);
    // The plan request in the answer gives the same plan.
    const PlanRequest alone = parse_plan_request(port["plan_request"], scene);
    const PlanResult plan = mirsplan::plan(scene, alone);
    EXPECT_EQ(json(plan.cost), port["cost"]);
    EXPECT_EQ(plan_result_to_json(plan, scene)["control_points"], port["control_points"]);
  }
  EXPECT_EQ(answer["ports"][0]["rank"], 1);
  EXPECT_LE(answer["ports"][0]["cost"].get<double>(), answer["ports"][1]["cost"].get<double>());
}

}  // namespace
}  // namespace mirsplan::api

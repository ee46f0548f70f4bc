#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene;

std::set<std::string> keys(const json& object) {
  std::set<std::string> names;
  for (const auto& item : object.items()) names.insert(item.key());
  return names;
}

TraceSample sample(std::optional<double> u, const Vec3& tip, double pd,
                   std::vector<double> by_object) {
  TraceSample s;
  s.u = u;
  s.tip = tip;
  s.pd = pd;
  s.pd_by_object = std::move(by_object);
  return s;
}

PlanResult hand_made_result() {
  PlanResult r;
  r.status = PlanStatus::succeeded;
  r.timed_out = true;
  r.control_points = {Vec3(1, 2, 3), Vec3(4.5, 5, 6), Vec3(7, 8, 9.25)};
  r.initial_cost = 290.7;
  r.cost = 12.5;
  r.cost_per_step = 0.125;
  r.evaluations = 1234;
  r.restarts = 3;
  r.elapsed_ms = 56.5;
  r.feasible = false;
  r.max_penetration_by_object = {1.2, 0.0};
  r.trace = {sample(0.0, Vec3(1, 2, 3), 3.1, {1.2, 0.0}),
             sample(1.0, Vec3(7, 8, 9.25), 0.0, {0.0, 0.0})};
  r.convergence = {{1, 290.7}, {40, 12.5}};
  return r;
}

TEST(PlanResultToJson, HasExactlyTheDocumentedFields) {
  const Scene scene = cube_scene();
  const json doc = plan_result_to_json(hand_made_result(), scene);
  const std::set<std::string> expected = {"status",
                                          "timed_out",
                                          "control_points",
                                          "initial_cost",
                                          "cost",
                                          "cost_per_step",
                                          "evaluations",
                                          "restarts",
                                          "elapsed_ms",
                                          "feasible",
                                          "max_penetration_by_object",
                                          "trace",
                                          "convergence"};
  EXPECT_EQ(keys(doc), expected);
  EXPECT_EQ(keys(doc["trace"][0]), (std::set<std::string>{"u", "tip", "pd", "pd_by_object"}));
  EXPECT_EQ(keys(doc["convergence"][0]), (std::set<std::string>{"evaluation", "cost"}));
}

TEST(PlanResultToJson, WritesTheValues) {
  const Scene scene = cube_scene();
  const json doc = plan_result_to_json(hand_made_result(), scene);
  EXPECT_EQ(doc["status"], "succeeded");
  EXPECT_EQ(doc["timed_out"], true);
  EXPECT_EQ(doc["control_points"], json::parse("[[1,2,3],[4.5,5,6],[7,8,9.25]]"));
  EXPECT_EQ(doc["initial_cost"], 290.7);
  EXPECT_EQ(doc["cost"], 12.5);
  EXPECT_EQ(doc["cost_per_step"], 0.125);
  EXPECT_EQ(doc["evaluations"], 1234);
  EXPECT_EQ(doc["restarts"], 3);
  EXPECT_EQ(doc["elapsed_ms"], 56.5);
  EXPECT_EQ(doc["feasible"], false);
  EXPECT_EQ(doc["max_penetration_by_object"], json::parse(R"({"liver": 1.2, "kidney": 0.0})"));
  ASSERT_EQ(doc["trace"].size(), 2u);
  EXPECT_EQ(doc["trace"][0]["u"], 0.0);
  EXPECT_EQ(doc["trace"][1]["u"], 1.0);
  EXPECT_EQ(doc["trace"][0]["tip"], json::parse("[1,2,3]"));
  EXPECT_EQ(doc["trace"][0]["pd"], 3.1);
  // Only the objects the pose penetrates; the end pose touches none.
  EXPECT_EQ(doc["trace"][0]["pd_by_object"], json::parse(R"({"liver": 1.2})"));
  EXPECT_EQ(doc["trace"][1]["pd_by_object"], json::object());
  EXPECT_EQ(doc["convergence"],
            json::parse(R"([{"evaluation": 1, "cost": 290.7}, {"evaluation": 40, "cost": 12.5}])"));
  // Numbers survive the text form exactly.
  EXPECT_EQ(json::parse(doc.dump()), doc);
}

TEST(PlanResultToJson, CancelledStatus) {
  PlanResult r = hand_made_result();
  r.status = PlanStatus::cancelled;
  EXPECT_EQ(plan_result_to_json(r, cube_scene())["status"], "cancelled");
}

TEST(PlanResultToJson, PerObjectValuesMustMatchTheScene) {
  PlanResult r = hand_made_result();
  r.max_penetration_by_object = {1.0, 2.0, 3.0};
  EXPECT_THROW(plan_result_to_json(r, cube_scene()), std::invalid_argument);
}

EvaluateResult hand_made_answer() {
  EvaluateResult r;
  r.cost = 4.0;
  r.cost_per_step = 2.0;
  r.feasible = true;
  r.max_penetration_by_object = {0.5, 0.0};
  r.trace = {sample(std::nullopt, Vec3(0, 0, 1), 1.0, {0.5, 0.0}),
             sample(std::nullopt, Vec3(0, 0, 2.5), 3.0, {0.0, 0.0})};
  return r;
}

TEST(EvaluateResultText, HasExactlyTheDocumentedFieldsAndNoUForTips) {
  const json doc = parse_json_text(evaluate_result_text(hand_made_answer(), cube_scene(), true));
  EXPECT_EQ(keys(doc), (std::set<std::string>{"cost", "cost_per_step", "feasible",
                                              "max_penetration_by_object", "trace"}));
  EXPECT_EQ(doc["cost"], 4.0);
  EXPECT_EQ(doc["cost_per_step"], 2.0);
  EXPECT_EQ(doc["feasible"], true);
  // The maxima stay complete: kidney's 0 is listed.
  EXPECT_EQ(doc["max_penetration_by_object"], json::parse(R"({"liver": 0.5, "kidney": 0.0})"));
  ASSERT_EQ(doc["trace"].size(), 2u);
  EXPECT_EQ(keys(doc["trace"][1]), (std::set<std::string>{"tip", "pd", "pd_by_object"}));
  EXPECT_EQ(doc["trace"][1]["tip"], json::parse("[0,0,2.5]"));
  EXPECT_EQ(doc["trace"][1]["pd"], 3.0);
}

TEST(EvaluateResultText, TraceListsOnlyPenetratedObjectsWithExactValues) {
  EvaluateResult r = hand_made_answer();
  // Depths whose shortest text is long, and one just above 0.
  r.trace[0].pd_by_object = {0.1 + 0.2, 5e-324};
  r.trace[1].pd_by_object = {0.0, 1.0 / 3.0};
  const json doc = parse_json_text(evaluate_result_text(r, cube_scene(), true));
  const json& first = doc["trace"][0]["pd_by_object"];
  EXPECT_EQ(keys(first), (std::set<std::string>{"kidney", "liver"}));
  EXPECT_EQ(first["liver"].get<double>(), 0.1 + 0.2);  // bit for bit
  EXPECT_EQ(first["kidney"].get<double>(), 5e-324);
  EXPECT_EQ(doc["trace"][1]["pd_by_object"], json::parse(R"({"kidney": 0.3333333333333333})"));
  EXPECT_EQ(doc["trace"][1]["pd_by_object"]["kidney"].get<double>(), 1.0 / 3.0);
}

TEST(EvaluateResultText, IsWhatDumpWritesCompactAndIndented) {
  EvaluateResult r = hand_made_answer();
  r.trace[0].u = 0.0;
  r.trace[1].u = 1.0;
  r.trace[1].tip = Vec3(-0.0, 1e-7, 123456789012345678.0);
  r.trace[1].pd_by_object = {0.0, 2.0};
  r.trace.push_back(sample(0.5, Vec3(1, 2, 3), 0.0, {0.0, 0.0}));  // "pd_by_object": {}
  r.feasible = false;
  for (int indent : {-1, 0, 1, 4}) {
    const std::string text = evaluate_result_text(r, cube_scene(), true, indent);
    // Re-dumping the parsed text reproduces it only if the writer formats as nlohmann does.
    EXPECT_EQ(parse_json_text(text).dump(indent), text) << "indent " << indent;
    const std::string totals = evaluate_result_text(r, cube_scene(), false, indent);
    EXPECT_EQ(parse_json_text(totals).dump(indent), totals) << "indent " << indent;
  }
  EXPECT_EQ(evaluate_result_text(r, cube_scene(), false),
            R"({"cost":4.0,"cost_per_step":2.0,"feasible":false,)"
            R"("max_penetration_by_object":{"kidney":0.0,"liver":0.5}})");
}

TEST(EvaluateResultText, WithoutTraceHasNoTraceKey) {
  EvaluateResult r = hand_made_answer();
  r.trace.clear();  // what the core returns for "trace": false
  const json doc = parse_json_text(evaluate_result_text(r, cube_scene(), false));
  EXPECT_EQ(keys(doc), (std::set<std::string>{"cost", "cost_per_step", "feasible",
                                              "max_penetration_by_object"}));
  EXPECT_EQ(doc["max_penetration_by_object"], json::parse(R"({"liver": 0.5, "kidney": 0.0})"));
}

TEST(EvaluateResultText, PerObjectValuesMustMatchTheScene) {
  EvaluateResult r = hand_made_answer();
  r.trace[1].pd_by_object = {1.0};
  EXPECT_THROW(evaluate_result_text(r, cube_scene(), true), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan::api

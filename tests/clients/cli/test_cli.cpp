// The `mirsplan` binary end to end: exit codes, outputs, no partial files.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <mirsplan/api/documents.h>

#include "tests/support/mesh_fixture.h"
#include "tests/support/test_paths.h"

namespace mirsplan {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mirsplan-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  CommandRun run(const std::string& arguments) const {
    const std::string command = "cd '" + dir_.string() + "' && '" + test::cli_path() + "' " +
                                arguments + " > stdout.txt 2> stderr.txt < /dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(path("stdout.txt")),
            test::read_file(path("stderr.txt"))};
  }

  // A small synthetic scene (4 organs, 300 points each) and its request.
  void small_scene() const {
    const CommandRun r =
        run("scene-gen --seed 3 --organs 4 --points 300 --scene-out s.json --request-out r.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }

  fs::path dir_;
};

TEST_F(Cli, PlanWritesTheResultDocumentAndASummary) {
  small_scene();
  api::json request = api::parse_json_text(test::read_file(path("r.json")));
  request["steps"] = 20;
  request["optimizer"]["max_evaluations"] = 150;
  write("r20.json", request.dump());
  const CommandRun r = run("plan --scene s.json --request r20.json --out result.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the document went to the file
  EXPECT_NE(r.err.find("plan succeeded: G = "), std::string::npos) << r.err;
  const api::json result = api::parse_json_text(test::read_file(path("result.json")));
  EXPECT_EQ(result["status"], "succeeded");
  EXPECT_LE(result["evaluations"].get<long>(), 150);
  EXPECT_GT(result["evaluations"].get<long>(), 8);  // past the ranking of the starts
  EXPECT_EQ(result["control_points"].size(), 6u);
  EXPECT_EQ(result["trace"].size(), 20u);
  EXPECT_LE(result["cost"].get<double>(), result["initial_cost"].get<double>());
  for (const char* field : {"initial_cost", "cost_per_step", "restarts", "elapsed_ms", "feasible",
                            "max_penetration_by_object", "convergence"})
    EXPECT_TRUE(result.contains(field)) << field;
}

TEST_F(Cli, PlanToStdoutWhenNoOutIsGiven) {
  small_scene();
  api::json request = api::parse_json_text(test::read_file(path("r.json")));
  request["steps"] = 10;
  request["optimizer"]["max_evaluations"] = 20;
  write("r10.json", request.dump());
  const CommandRun r = run("plan --scene s.json --request r10.json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(api::parse_json_text(r.out)["trace"].size(), 10u);
}

TEST_F(Cli, InvalidRequestPrintsEveryErrorExitsTwoAndWritesNothing) {
  small_scene();
  api::json request = api::parse_json_text(test::read_file(path("r.json")));
  request["degre"] = 4;
  request["steps"] = 1;
  request["probe"]["radius"] = -1;
  write("bad.json", request.dump());
  const CommandRun r = run("plan --scene s.json --request bad.json --out result.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/degre: unknown field"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/steps:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/probe/radius:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("result.json")));
  EXPECT_EQ(r.out, "");
}

// A port search over the top of a box above the scene (written as an STL and
// given with --surface): the ports' plans are what `mirsplan plan` gives for
// the plan requests in the answer.
TEST_F(Cli, PortsRanksTheWallAndEachPortIsThePlanOfItsRequest) {
  small_scene();
  const api::json plan_request = api::parse_json_text(test::read_file(path("r.json")));
  const Scene scene =
      api::build_scene(api::parse_scene(api::parse_json_text(test::read_file(path("s.json")))));
  const Box bounds = scene.bounds();
  // The wall: a slab whose top is 20 mm above the scene (its starts, 15 mm
  // in, lie inside the default box: the scene bounds + 10 mm).
  const Vec3 lo(bounds.min.x(), bounds.min.y(), bounds.max.z() + 15);
  const Vec3 hi(bounds.max.x(), bounds.max.y(), bounds.max.z() + 20);
  write("wall.stl", testing_support::binary_stl(testing_support::box_mesh(lo, hi)));
  api::json request = {{"goal", plan_request["goal"]},
                       {"candidates", {{"spacing", 20}}},
                       {"top", 2},
                       {"degree", 3},
                       {"steps", 20},
                       {"optimizer", {{"max_evaluations", 150}}}};
  write("p.json", request.dump());
  const CommandRun r =
      run("ports --scene s.json --request p.json --surface wall.stl --out ports.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("done: "), std::string::npos) << r.err;
  const api::json answer = api::parse_json_text(test::read_file(path("ports.json")));
  EXPECT_EQ(answer["status"], "succeeded");
  const api::json& counts = answer["counts"];
  const int candidates = counts["candidates"];
  EXPECT_EQ(static_cast<std::size_t>(candidates), answer["candidates"].size());
  int rejected = 0;
  for (const auto& [reason, n] : counts["rejected"].items()) rejected += n.get<int>();
  EXPECT_EQ(counts["planned"].get<int>() + counts["pruned"].get<int>() + rejected, candidates);
  // The bottom of the slab faces the scene: its way in runs against the
  // inward normal, so it is rejected by angle.
  EXPECT_GT(counts["rejected"]["angle"].get<int>(), 0);
  ASSERT_EQ(answer["ports"].size(), 2u);
  for (const api::json& port : answer["ports"]) {
    write("port.json", port["plan_request"].dump());
    const CommandRun p = run("plan --scene s.json --request port.json --out plan.json --quiet");
    ASSERT_EQ(p.exit_code, 0) << p.err;
    const api::json planned = api::parse_json_text(test::read_file(path("plan.json")));
    EXPECT_EQ(planned["control_points"], port["control_points"]);
    EXPECT_EQ(planned["cost"], port["cost"]);
  }
}

TEST_F(Cli, PortsWithABadRequestExitsTwoNamingEachFieldAndWritesNothing) {
  small_scene();
  write("bad.json", R"({"candidates": {"points": [[0, 0, 0]], "spacing": 5}, "top": 0})");
  const CommandRun r = run("ports --scene s.json --request bad.json --out ports.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/goal: is required"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/candidates/spacing: belongs to a"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/top:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("ports.json")));
  const CommandRun s = run("ports --scene s.json --request bad.json --surface missing.stl");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--surface: "), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("missing.stl"), std::string::npos) << s.err;
}

// Two organs as STL files beside a manifest (paths relative to its folder).
void write_import(const std::function<void(const std::string&, const std::string&)>& write) {
  write("meshes/box.stl",
        testing_support::binary_stl(testing_support::box_mesh({0, 0, 0}, {10, 10, 10})));
  TriangleMesh ball = testing_support::sphere_mesh(5.0, 2);
  for (Vec3& v : ball.vertices) v += Vec3(30, 5, 5);
  write("meshes/ball.stl", testing_support::ascii_stl(ball));
  write("m.json", R"({"name": "two", "coordinate_system": "LPS", "units": "mm",
    "objects": [{"name": "liver", "mesh": "meshes/box.stl"},
                {"name": "lump", "mesh": "meshes/ball.stl", "stiffness": 3}]})");
}

TEST_F(Cli, SceneImportWritesASceneThatPlanTakesAndAReport) {
  fs::create_directories(path("meshes"));
  write_import([&](const std::string& n, const std::string& t) { write(n, t); });
  const CommandRun r = run("scene-import --manifest m.json --scene-out s.json --report rep.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[1/2]"), std::string::npos) << r.err;  // a progress line an organ
  EXPECT_NE(r.err.find("[2/2]"), std::string::npos) << r.err;
  const api::json report = api::parse_json_text(test::read_file(path("rep.json")));
  ASSERT_EQ(report["objects"].size(), 2u);
  EXPECT_EQ(report["objects"][0]["name"], "liver");
  EXPECT_EQ(report["objects"][0]["stiffness_from"], "preset");
  EXPECT_EQ(report["objects"][1]["stiffness"], 3.0);
  write("r.json", R"({"entry_point": [-8, 5, 5], "start": [-5, 5, 5], "goal": [42, 5, 5]})");
  const CommandRun plan = run("plan --scene s.json --request r.json --out result.json --quiet");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const api::json result = api::parse_json_text(test::read_file(path("result.json")));
  // The straight first path runs through both imported organs, so it costs.
  EXPECT_GT(result["initial_cost"].get<double>(), 0.0);
  EXPECT_LT(result["cost"].get<double>(), result["initial_cost"].get<double>());
  // Without --scene-out the scene goes to stdout.
  const CommandRun to_stdout = run("scene-import --manifest m.json --quiet");
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, test::read_file(path("s.json")));
}

TEST_F(Cli, SceneImportOfABadFileExitsTwoAndWritesNothing) {
  fs::create_directories(path("meshes"));
  write_import([&](const std::string& n, const std::string& t) { write(n, t); });
  write("meshes/ball.stl", "solid broken\n  facet normal 0 0 0\n");
  const CommandRun r = run("scene-import --manifest m.json --scene-out s.json --report rep.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/objects/1/mesh: meshes/ball.stl: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("s.json")));
  EXPECT_FALSE(fs::exists(path("rep.json")));
  fs::remove(path("meshes/box.stl"));
  const CommandRun missing = run("scene-import --manifest m.json --scene-out s.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/objects/0/mesh: meshes/box.stl: cannot read"), std::string::npos)
      << missing.err;
  EXPECT_FALSE(fs::exists(path("s.json")));
}

TEST_F(Cli, InvalidSceneNamesTheObjectAndPart) {
  write("s.json", R"({"objects": [{"name": "liver", "stiffness": 2,
      "parts": [{"points": [[0,0,0],[1,0,0],[0,1,0]]}]}]})");
  write("r.json", R"({"entry_point": [0,0,50], "start": [0,0,5], "goal": [0.5,0.5,0]})");
  const CommandRun r = run("plan --scene s.json --request r.json --out result.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/objects/0/parts/0/points: 3 points, a part needs at least 4"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("result.json")));
}

TEST_F(Cli, MalformedJsonAndMissingFilesExitTwo) {
  write("s.json", R"({"objects": [)");
  CommandRun r = run("plan --scene s.json --request r.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("invalid JSON"), std::string::npos) << r.err;
  r = run("plan --scene nowhere.json --request r.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read file"), std::string::npos) << r.err;
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("plan --scene s.json").exit_code, 2);
  EXPECT_EQ(run("plan --scene s.json --request r.json --frobnicate 1").exit_code, 2);
  EXPECT_EQ(run("launch").exit_code, 2);
  EXPECT_EQ(run("bench table2").exit_code, 2);
  EXPECT_EQ(run("scene-gen --organs 1").exit_code, 2);
}

TEST_F(Cli, EvaluatePrintsCostAndTrace) {
  small_scene();
  const api::json request = api::parse_json_text(test::read_file(path("r.json")));
  api::json evaluate = {{"entry_point", request["entry_point"]},
                        {"control_points", {request["start"], request["goal"]}},
                        {"steps", 7}};
  write("e.json", evaluate.dump());
  const CommandRun r = run("evaluate --scene s.json --request e.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json answer = api::parse_json_text(r.out);
  EXPECT_EQ(answer["trace"].size(), 7u);
  double sum = 0;
  for (const auto& s : answer["trace"]) sum += s["pd"].get<double>();
  EXPECT_NEAR(answer["cost"].get<double>(), sum, 1e-9);
  // The writer indents as every other CLI document (dump(1)).
  EXPECT_EQ(r.out, answer.dump(1) + "\n");

  evaluate["trace"] = false;
  write("totals.json", evaluate.dump());
  const CommandRun totals = run("evaluate --scene s.json --request totals.json --out a.json");
  ASSERT_EQ(totals.exit_code, 0) << totals.err;
  const api::json short_answer = api::parse_json_text(test::read_file(path("a.json")));
  EXPECT_FALSE(short_answer.contains("trace"));
  EXPECT_EQ(short_answer["cost"], answer["cost"]);
  EXPECT_EQ(short_answer["max_penetration_by_object"], answer["max_penetration_by_object"]);
  EXPECT_NE(totals.err.find("over 7 poses"), std::string::npos) << totals.err;

  evaluate["trace"] = "no";
  write("bad.json", evaluate.dump());
  const CommandRun bad = run("evaluate --scene s.json --request bad.json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/trace: must be true or false"), std::string::npos) << bad.err;
}

TEST_F(Cli, SceneGenIsDeterministicAndTheShippedExampleIsItsDefault) {
  ASSERT_EQ(run("scene-gen --scene-out a.json --request-out ar.json").exit_code, 0);
  ASSERT_EQ(run("scene-gen --seed 1 --scene-out b.json --request-out br.json").exit_code, 0);
  EXPECT_EQ(test::read_file(path("a.json")), test::read_file(path("b.json")));
  EXPECT_EQ(test::read_file(path("ar.json")), test::read_file(path("br.json")));
  const std::string examples = test::source_dir() + "/clients/examples/";
  EXPECT_EQ(test::read_file(path("a.json")),
            test::read_file(examples + "synthetic-abdomen.scene.json"));
  EXPECT_EQ(test::read_file(path("ar.json")),
            test::read_file(examples + "synthetic-abdomen.request.json"));
  ASSERT_EQ(run("scene-gen --seed 2 --scene-out c.json --request-out cr.json").exit_code, 0);
  EXPECT_NE(test::read_file(path("a.json")), test::read_file(path("c.json")));
}

TEST_F(Cli, BenchTable1PrintsFifteenRowsAsJson) {
  small_scene();
  api::json request = api::parse_json_text(test::read_file(path("r.json")));
  request["optimizer"]["max_evaluations"] = 30;
  write("r30.json", request.dump());
  const CommandRun r = run("bench table1 --scene s.json --request r30.json --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json rows = api::parse_json_text(r.out);
  ASSERT_EQ(rows.size(), 15u);
  int i = 0;
  for (int steps : {50, 100, 150})
    for (int degree = 3; degree <= 7; ++degree, ++i) {
      EXPECT_EQ(rows[i]["degree"], degree);
      EXPECT_EQ(rows[i]["steps"], steps);
      EXPECT_EQ(rows[i]["method"], "multistart");  // the default
      EXPECT_LE(rows[i]["evaluations"].get<double>(), 30.0);
      EXPECT_LE(rows[i]["cost"].get<double>(), rows[i]["initial_cost"].get<double>());
      EXPECT_GT(rows[i]["time_ms"].get<double>(), 0.0);  // measured: at least one evaluation ran
    }
}

TEST_F(Cli, BenchTable1ComparesMethodsOverSeedsAndKeepsTheBestKnownG) {
  small_scene();
  api::json request = api::parse_json_text(test::read_file(path("r.json")));
  request["optimizer"]["max_evaluations"] = 40;
  write("r40.json", request.dump());
  const std::string compare =
      "bench table1 --scene s.json --request r40.json --compare nelder-mead,DEFAULT "
      "--seeds 3 --cells 3x50,4x20 --json";
  const CommandRun r = run(compare);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json rows = api::parse_json_text(r.out);
  ASSERT_EQ(rows.size(), 4u);  // two cells x two methods
  // The best-known G of each cell went on record (the CLI runs in dir_).
  const std::string optima_path = path(
      "tests/bench/optima/" +
      std::string(api::parse_json_text(test::read_file(path("s.json")))["name"]) + "--r40.json");
  const api::json optima = api::parse_json_text(test::read_file(optima_path));
  ASSERT_EQ(optima["cells"].size(), 2u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const api::json& row = rows[i];
    EXPECT_EQ(row["method"], i % 2 == 0 ? "nelder-mead" : "multistart");
    EXPECT_EQ(row["degree"], i < 2 ? 3 : 4);
    EXPECT_EQ(row["steps"], i < 2 ? 50 : 20);
    const double lowest = row["lowest"], mid = row["median"], p90 = row["p90"],
                 worst = row["worst"];
    const double best = row["best_known"];
    EXPECT_LE(lowest, mid);
    EXPECT_LE(mid, p90);
    EXPECT_LE(p90, worst);
    EXPECT_LE(best, lowest);
    EXPECT_DOUBLE_EQ(row["p90_gap"].get<double>(), p90 / best - 1.0);
    EXPECT_DOUBLE_EQ(row["worst_gap"].get<double>(), worst / best - 1.0);
    EXPECT_LE(row["evaluations"].get<double>(), 40.0);
    const api::json& cell = optima["cells"][i / 2];
    EXPECT_EQ(cell["degree"], row["degree"]);
    EXPECT_EQ(cell["cost"].get<double>(), best);
    EXPECT_EQ(cell["control_points"].size(), row["degree"].get<std::size_t>() + 1);
  }
  EXPECT_EQ(rows[0]["evaluations"].get<double>(), 40.0);  // Nelder–Mead uses its whole budget here
  EXPECT_EQ(rows[0]["time_ratio_to_nelder_mead"].get<double>(), 1.0);
  // The stored control points reach the stored G (evaluate them).
  const api::json& cell = optima["cells"][0];
  api::json e = {{"entry_point", request["entry_point"]},
                 {"control_points", cell["control_points"]},
                 {"steps", 50}};
  write("e.json", e.dump());
  const CommandRun ev = run("evaluate --scene s.json --request e.json");
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  EXPECT_NEAR(api::parse_json_text(ev.out)["cost"].get<double>(), cell["cost"].get<double>(),
              1e-9 * cell["cost"].get<double>());
  // A stored value lower than any run stays; nothing is replaced by a worse one.
  api::json lowered = optima;
  lowered["cells"][0]["cost"] = 0.5 * cell["cost"].get<double>();
  write("tests/bench/optima/" + fs::path(optima_path).filename().string(), lowered.dump());
  ASSERT_EQ(run(compare).exit_code, 0);
  EXPECT_EQ(api::parse_json_text(test::read_file(optima_path))["cells"][0]["cost"],
            lowered["cells"][0]["cost"]);
  // A record of another scene or request is refused, not mixed in.
  lowered["fingerprint"] = "0000000000000000";
  write("tests/bench/optima/" + fs::path(optima_path).filename().string(), lowered.dump());
  EXPECT_EQ(run(compare).exit_code, 1);
  EXPECT_EQ(run("bench table1 --compare nelder-mead,simplex").exit_code, 2);
  EXPECT_EQ(run("bench table1 --compare nelder-mead,DEFAULT --method nelder-mead").exit_code, 2);
  EXPECT_EQ(run("bench table1 --compare DEFAULT/restarts=x").exit_code, 2);
  EXPECT_EQ(run("bench table1 --compare DEFAULT --cells 3x").exit_code, 2);
}

TEST_F(Cli, BenchEvaluateRunsTheCommandWithAndWithoutTraceAsJson) {
  small_scene();
  const CommandRun r =
      run("bench evaluate --scene s.json --request r.json --poses 40 --repeats 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;  // it fails when the answers disagree on G or on the text
  const api::json rows = api::parse_json_text(r.out);
  ASSERT_EQ(rows.size(), 2u);  // the synthetic abdomen, then s.json + r.json
  EXPECT_EQ(rows[0]["objects"], 10);
  EXPECT_EQ(rows[1]["objects"], 4);
  for (const api::json& row : rows) {
    EXPECT_EQ(row["poses"], 40);
    EXPECT_EQ(row["repeats"], 1);
    EXPECT_EQ(row["engine"], "exact");
    for (const char* field :
         {"baseline_us_per_pose", "no_trace_us_per_pose", "trace_us_per_pose",
          "core_no_trace_us_per_pose", "core_trace_us_per_pose", "writing_us_per_pose"})
      EXPECT_TRUE(row[field].is_number()) << field;
    // 40 samples of at least {"pd", "pd_by_object", "tip"} against the totals alone.
    EXPECT_GT(row["trace_answer_mb"].get<double>(),
              row["no_trace_answer_mb"].get<double>() + 40 * 50e-6);
    EXPECT_GT(row["no_trace_answer_mb"].get<double>(), 0.0);
    EXPECT_GT(row["cost"].get<double>(), 0.0);  // the trajectories cross the organs
    // libccd's EPA stops short of PD, never beyond it (PenetrationAccuracy), so its G is no larger.
    EXPECT_LE(row["baseline_cost"].get<double>(), row["cost"].get<double>() + 1e-6) << row.dump();
  }
  EXPECT_EQ(run("bench evaluate --poses 1").exit_code, 2);
  EXPECT_EQ(run("bench evaluate --scene s.json").exit_code, 2);
}

TEST_F(Cli, BenchPdComparesTheEnginesAndScalesAsJson) {
  small_scene();
  const CommandRun r =
      run("bench pd --scene s.json --request r.json --trajectories 2 --repeats 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("machine: "), std::string::npos) << r.err;
  const api::json rows = api::parse_json_text(r.out);
  ASSERT_TRUE(rows.is_array());
  ASSERT_GE(rows.size(), 1u);
  EXPECT_EQ(rows[0]["kind"], "machine");
  EXPECT_GE(rows[0]["nproc"].get<int>(), 1);
  std::vector<api::json> engines, points, organs;
  for (const api::json& row : rows) {
    if (row["kind"] == "engines") engines.push_back(row);
    if (row["kind"] == "scaling" && row["group"] == "points") points.push_back(row);
    if (row["kind"] == "scaling" && row["group"] == "organs") organs.push_back(row);
  }
  ASSERT_EQ(engines.size(), 2u);  // the synthetic abdomen, then s.json + r.json
  EXPECT_NE(engines[1]["scene"].get<std::string>().find("s.json"), std::string::npos);
  EXPECT_EQ(engines[1]["objects"], 4);
  for (const api::json& row : engines) {
    EXPECT_EQ(row["engine"], "exact");
    EXPECT_EQ(row["degree"], 5);
    EXPECT_EQ(row["steps"], 150);
    EXPECT_EQ(row["trajectories"], 2);
    EXPECT_EQ(row["repeats"], 1);
    EXPECT_GT(row["engine_ms_per_g"].get<double>(), 0.0);
    EXPECT_GT(row["baseline_ms_per_g"].get<double>(), 0.0);
    EXPECT_GT(row["ratio"].get<double>(), 0.0);
    EXPECT_TRUE(std::isfinite(row["max_abs_g_diff"].get<double>())) << row.dump();
    EXPECT_GT(row["reference_pairs"].get<int>(), 0) << row.dump();
    ASSERT_TRUE(row["max_error"].is_number()) << row.dump();
    EXPECT_LE(row["max_error"].get<double>(), 1e-6) << row.dump();
  }
  ASSERT_EQ(points.size(), 3u);
  ASSERT_EQ(organs.size(), 3u);
  int i = 0;
  for (int p : {3000, 30000, 300000}) EXPECT_EQ(points[i++]["points_per_organ"], p);
  i = 0;
  for (int k : {10, 100, 1000}) EXPECT_EQ(organs[i++]["organs"], k);
  EXPECT_EQ(points[0]["ratio_to_first"].get<double>(), 1.0);
  EXPECT_EQ(organs[0]["ratio_to_first"].get<double>(), 1.0);
  for (const auto* group : {&points, &organs})
    for (const api::json& row : *group)
      if (!row.contains("skipped")) {
        EXPECT_GT(row["engine_ms_per_g"].get<double>(), 0.0) << row.dump();
        EXPECT_GT(row["parts"].get<int>(), 0) << row.dump();
      }
}

// mirsplan export (issue 27, item 7): a small plan, then its three files.
class CliExport : public Cli {
 protected:
  void planned() {
    small_scene();
    api::json request = api::parse_json_text(test::read_file(path("r.json")));
    request["steps"] = 20;
    request["optimizer"]["max_evaluations"] = 60;
    write("r20.json", request.dump());
    const CommandRun r = run("plan --scene s.json --request r20.json --out result.json --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  CommandRun export_as(const std::string& format, const std::string& out) const {
    return run("export --result result.json --scene s.json --request r20.json --format " + format +
               " --out " + out);
  }
  // Every file of the test's folder: what a run left behind.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(CliExport, WritesEachFormatAndTheMarkupsFollowSlicersSchema) {
  planned();
  for (const char* format : {"slicer", "stl", "csv"}) {
    const CommandRun r = export_as(format, std::string("plan.") + format);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("records no coordinate_system"), std::string::npos) << r.err;
  }
  // The markups against 3D Slicer's published schema, by python3-jsonschema.
  const std::string schema =
      test::source_dir() + "/tests/support/slicer/markups-schema-v1.0.3.json";
  write("validate.py",
        "import json, sys\n"
        "from jsonschema import Draft7Validator\n"
        "schema = json.load(open(sys.argv[1]))\n"
        "errors = [e.message for e in "
        "Draft7Validator(schema).iter_errors(json.load(open(sys.argv[2])))]\n"
        "print(errors)\n"
        "sys.exit(1 if errors else 0)\n");
  const std::string command = "cd '" + dir_.string() + "' && /usr/bin/python3 validate.py '" +
                              schema + "' plan.slicer > validate.txt 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << test::read_file(path("validate.txt"));
  const api::json markups = api::parse_json_text(test::read_file(path("plan.slicer")));
  const api::json result = api::parse_json_text(test::read_file(path("result.json")));
  ASSERT_EQ(markups["markups"][0]["controlPoints"].size(), 20u);
  for (std::size_t i = 0; i < 20; ++i)
    EXPECT_EQ(markups["markups"][0]["controlPoints"][i]["position"], result["trace"][i]["tip"]);
  EXPECT_EQ(markups["markups"][0]["name"], "result tip path");  // named after the result file
  const std::string stl = test::read_file(path("plan.stl"));
  ASSERT_GE(stl.size(), 84u);
  const std::uint32_t triangles = std::uint8_t(stl[80]) | std::uint8_t(stl[81]) << 8 |
                                  std::uint8_t(stl[82]) << 16 |
                                  std::uint32_t(std::uint8_t(stl[83])) << 24;
  EXPECT_GT(triangles, 1000u);
  EXPECT_EQ(stl.size(), 84 + 50 * std::size_t(triangles));
  const std::string csv = test::read_file(path("plan.csv"));
  std::string header = "u,tip_x,tip_y,tip_z";
  const api::json scene = api::parse_json_text(test::read_file(path("s.json")));
  for (const api::json& o : scene["objects"]) header += ",pd_" + o["name"].get<std::string>();
  EXPECT_EQ(csv.substr(0, csv.find("\r\n")), header);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21);
}

TEST_F(CliExport, TakesThePlanAsTheServerGivesIt) {
  planned();
  const Scene scene =
      api::build_scene(api::parse_scene(api::parse_json_text(test::read_file(path("s.json")))));
  const api::json request = api::parse_json_text(test::read_file(path("r20.json")));
  const api::json plan = {
      {"id", "pl_0123456789abcdef0123456789abcdef"},
      {"status", "succeeded"},
      {"request", api::plan_request_to_json(api::parse_plan_request(request, scene))},
      {"result", api::parse_json_text(test::read_file(path("result.json")))}};
  write("plan.json", plan.dump());
  const CommandRun r =
      run("export --result plan.json --scene s.json --format slicer --out plan.mrk.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json markups = api::parse_json_text(test::read_file(path("plan.mrk.json")));
  EXPECT_EQ(markups["mirsplan"]["plan"], "pl_0123456789abcdef0123456789abcdef");
  ASSERT_EQ(export_as("csv", "a.csv").exit_code, 0);
  ASSERT_EQ(run("export --result plan.json --scene s.json --format csv --out b.csv").exit_code, 0);
  EXPECT_EQ(test::read_file(path("a.csv")), test::read_file(path("b.csv")));
  // A plan without a result has nothing to export.
  api::json queued = plan;
  queued["status"] = "queued";
  queued["result"] = nullptr;
  write("queued.json", queued.dump());
  const CommandRun none =
      run("export --result queued.json --scene s.json --format csv --out c.csv");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("has no result (status \"queued\")"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(path("c.csv")));
}

TEST_F(CliExport, BadInputExitsTwoNamingTheFlagAndWritesNothing) {
  planned();
  const std::vector<std::string> before = files();
  const CommandRun format = export_as("obj", "out.obj");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.err.find("--format must be one of slicer, stl, csv, got 'obj'"),
            std::string::npos)
      << format.err;
  const CommandRun no_request =
      run("export --result result.json --scene s.json --format stl --out out.stl");
  EXPECT_EQ(no_request.exit_code, 2);
  EXPECT_NE(no_request.err.find("--request is required"), std::string::npos) << no_request.err;
  const CommandRun no_out =
      run("export --result result.json --scene s.json --request r20.json --format csv");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--out is required"), std::string::npos) << no_out.err;
  // A result of another scene: its depths name organs this scene does not have.
  write("other.json", R"({"objects": [{"name": "liver", "stiffness": 2, "points": [[0,0,0],[90,0,0],
      [0,90,0],[0,0,90],[90,90,90]]}]})");
  const CommandRun other =
      run("export --result result.json --scene other.json --request r20.json --format csv "
          "--out out.csv");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("the scene has no object of this name"), std::string::npos) << other.err;
  // Nothing half-written either when the file cannot be written at all.
  const CommandRun unwritable = export_as("csv", "missing/out.csv");
  EXPECT_EQ(unwritable.exit_code, 1);
  EXPECT_NE(unwritable.err.find("cannot write 'missing/out.csv'"), std::string::npos)
      << unwritable.err;
  std::vector<std::string> after = files();
  after.erase(std::remove(after.begin(), after.end(), "other.json"), after.end());
  EXPECT_EQ(after, before);
}

}  // namespace
}  // namespace mirsplan

namespace mirsplan {
namespace {

// mirsplan fidelity (issue 28, item 4): the imported box and ball are
// convex, so their hulls are exactly their surfaces and model and truth agree.
class CliFidelity : public Cli {
 protected:
  void imported() {
    fs::create_directories(path("meshes"));
    write_import([&](const std::string& n, const std::string& t) { write(n, t); });
    const CommandRun r = run("scene-import --manifest m.json --scene-out s.json --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Tips every mm from x = -5.5 to 41.5 along the line through both organs.
    write("p.json", R"({"entry_point": [-8, 5, 5], "steps": 48,
                        "control_points": [[-5.5, 5, 5], [41.5, 5, 5]]})");
  }
};

TEST_F(CliFidelity, StraightPathThroughTwoConvexOrgansAgreesPoseByPose) {
  imported();
  const CommandRun r =
      run("fidelity --manifest m.json --scene s.json --request p.json --out f.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json f = api::parse_json_text(test::read_file(path("f.json")));
  EXPECT_EQ(f["poses"], 48);
  EXPECT_EQ(f["threshold_mm"], 0.5);
  EXPECT_TRUE(f["without_source"].empty());
  ASSERT_EQ(f["by_object"].size(), 2u);
  // The box is entered from x = 0: the 42 tips at x = 0.5 .. 41.5 touch it.
  EXPECT_EQ(f["by_object"][0]["name"], "liver");
  EXPECT_EQ(f["by_object"][0]["pairs"], 42);
  EXPECT_NEAR(f["by_object"][0]["max_true_depth"].get<double>(), 5.0, 0.05);
  EXPECT_GT(f["by_object"][1]["pairs"].get<int>(), 10);
  EXPECT_EQ(f["totals"]["phantom"], 0);
  EXPECT_EQ(f["totals"]["missed"], 0);
  // The tip at x = 3.5 is 3.5 mm into the box: its deepest point.
  const api::json& pose = f["trace"][9];
  EXPECT_NEAR(pose["tip"][0].get<double>(), 3.5, 1e-12);
  ASSERT_EQ(pose["organs"].size(), 1u);
  EXPECT_EQ(pose["organs"][0]["agreement"], "contact");
  EXPECT_NEAR(pose["organs"][0]["true_distance"].get<double>(), -3.5, 0.05);
  EXPECT_NE(r.err.find("liver"), std::string::npos) << r.err;  // the summary's row
}

TEST_F(CliFidelity, TakesAPlanResultWithItsRequest) {
  imported();
  write("r.json", R"({"entry_point": [-8, 5, 5], "start": [-5, 5, 5], "goal": [42, 5, 5],
                      "steps": 30, "optimizer": {"max_evaluations": 60}})");
  ASSERT_EQ(run("plan --scene s.json --request r.json --out result.json --quiet").exit_code, 0);
  const CommandRun r = run(
      "fidelity --manifest m.json --scene s.json --result result.json --request r.json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const api::json f = api::parse_json_text(r.out);  // stdout without --out
  const api::json result = api::parse_json_text(test::read_file(path("result.json")));
  EXPECT_EQ(f["poses"], 30);
  EXPECT_EQ(f["trace"][29]["tip"], result["trace"][29]["tip"]);
  EXPECT_TRUE(r.err.empty()) << r.err;
  // Without its request a result says too little.
  const CommandRun bare = run("fidelity --manifest m.json --scene s.json --result result.json");
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--request is required"), std::string::npos) << bare.err;
}

TEST_F(CliFidelity, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  imported();
  write("out.json", R"({"entry_point": [-8, 5, 5], "control_points": [[-5, 5, 5], [900, 5, 5]]})");
  const CommandRun outside =
      run("fidelity --manifest m.json --scene s.json --request out.json --out f.json");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.err.find("/control_points/1"), std::string::npos) << outside.err;
  EXPECT_NE(outside.err.find("outside the default box"), std::string::npos) << outside.err;
  EXPECT_FALSE(fs::exists(path("f.json")));
  const CommandRun neither = run("fidelity --manifest m.json --scene s.json");
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("--result"), std::string::npos) << neither.err;
  write("other.json",
        R"({"name": "x", "objects": [{"name": "kidney_left", "mesh": "meshes/box.stl"}]})");
  const CommandRun unmatched =
      run("fidelity --manifest other.json --scene s.json --request p.json --out f.json");
  EXPECT_EQ(unmatched.exit_code, 2);
  EXPECT_NE(unmatched.err.find("names none of the scene's objects"), std::string::npos)
      << unmatched.err;
  EXPECT_FALSE(fs::exists(path("f.json")));
}

}  // namespace
}  // namespace mirsplan

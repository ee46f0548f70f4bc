// The exports of a plan (plan_export.h): what they read of the result, the
// CSV's round trip, the markups' points, the STL's layout and volume. The
// markups are checked against 3D Slicer's schema by an independent
// validator in tests/integration/test_export.py and tests/clients/cli/test_cli.cpp.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/api/plan_export.h>
#include <mirsplan/mesh.h>
#include <mirsplan/swept_volume.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::cube_scene_spec;
using test::has_error;
using test::validation_errors;

// A short plan on the cube scene, through both organs.
struct Planned {
  Scene scene;
  PlanRequest request;
  json result;
};

Planned planned(const std::string& coordinate_system = "") {
  SceneSpec spec = cube_scene_spec();
  spec.coordinate_system = coordinate_system;
  Planned p{Scene::build(spec), {}, {}};
  p.request = parse_plan_request(
      json::parse(R"({"entry_point": [15, 5, 40], "start": [5, 5, 20], "goal": [25, 3, 2],
                      "degree": 3, "steps": 12, "optimizer": {"max_evaluations": 40}})"),
      p.scene);
  p.result = plan_result_to_json(plan(p.scene, p.request), p.scene);
  return p;
}

// RFC 4180 records: quoted fields with doubled quotes, CRLF line ends.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"', ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      rows.emplace_back(1), ++i;
    } else {
      rows.back().back() += c;
    }
  }
  EXPECT_EQ(rows.back(), std::vector<std::string>(1)) << "the last record ends with CRLF";
  rows.pop_back();
  return rows;
}

double number_of(const std::string& text) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value;
  in >> value;
  EXPECT_TRUE(in.eof() && !in.fail()) << text;
  return value;
}

TEST(PlanExport, FormatsByName) {
  EXPECT_EQ(parse_export_format("slicer"), ExportFormat::slicer);
  EXPECT_EQ(parse_export_format("stl"), ExportFormat::stl);
  EXPECT_EQ(parse_export_format("csv"), ExportFormat::csv);
  EXPECT_EQ(parse_export_format("STL"), std::nullopt);
  EXPECT_EQ(parse_export_format(""), std::nullopt);
  EXPECT_EQ(export_format_names(), "slicer, stl, csv");
}

TEST(PlanExport, ReadsTheTraceBackExactly) {
  const Planned p = planned();
  const PlanExport e = read_plan_export("pl_x", p.request, p.result, p.scene);
  EXPECT_EQ(e.entry_point, p.request.entry_point);
  EXPECT_EQ(e.probe.radius, p.request.probe.radius);
  ASSERT_EQ(e.trace.size(), 12u);
  for (std::size_t i = 0; i < e.trace.size(); ++i) {
    const json& sample = p.result["trace"][i];
    EXPECT_EQ(e.trace[i].tip, Vec3(sample["tip"][0], sample["tip"][1], sample["tip"][2]));
    EXPECT_EQ(*e.trace[i].u, sample["u"].get<double>());
    ASSERT_EQ(e.trace[i].pd_by_object.size(), 2u);
    for (std::size_t o = 0; o < 2; ++o) {
      const std::string name = p.scene.objects()[o].name;
      EXPECT_EQ(e.trace[i].pd_by_object[o], sample["pd_by_object"].value(name, 0.0));
    }
  }
}

TEST(PlanExport, CsvRoundTripsTheTrace) {
  const Planned p = planned();
  const PlanExport e = read_plan_export("pl_x", p.request, p.result, p.scene);
  const ExportedFile file = export_plan(e, p.scene, ExportFormat::csv);
  EXPECT_EQ(file.media_type, "text/csv; charset=utf-8");
  EXPECT_EQ(file.suffix, ".csv");
  const auto rows = parse_csv(file.content);
  ASSERT_EQ(rows.size(), 1 + e.trace.size());
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"u", "tip_x", "tip_y", "tip_z", "pd_liver", "pd_kidney"}));
  bool some_depth = false;
  for (std::size_t i = 0; i < e.trace.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), 6u);
    EXPECT_EQ(number_of(row[0]), *e.trace[i].u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(number_of(row[1 + k]), e.trace[i].tip[k]);
    for (int o = 0; o < 2; ++o) EXPECT_EQ(number_of(row[4 + o]), e.trace[i].pd_by_object[o]);
    some_depth = some_depth || e.trace[i].pd_by_object[0] > 0 || e.trace[i].pd_by_object[1] > 0;
  }
  EXPECT_TRUE(some_depth) << "the plan should cross an organ, so that depths are tested";
}

TEST(PlanExport, CsvQuotesAHeaderFieldThatNeedsIt) {
  SceneSpec spec = cube_scene_spec();  // core takes any name; the documents do not
  spec.objects[0].name = "left, \"upper\" lobe";
  const Scene scene = Scene::build(spec);
  PlanExport e;
  e.trace.push_back({0.5, Vec3(1, 2, 3), 0.0, {0.25, 0.0}});
  const std::string csv = trace_csv(e, scene);
  EXPECT_EQ(csv.substr(0, csv.find("\r\n")),
            "u,tip_x,tip_y,tip_z,\"pd_left, \"\"upper\"\" lobe\",pd_kidney");
  EXPECT_EQ(parse_csv(csv)[0][4], "pd_left, \"upper\" lobe");
  EXPECT_EQ(parse_csv(csv)[1],
            (std::vector<std::string>{"0.5", "1.0", "2.0", "3.0", "0.25", "0.0"}));
}

TEST(PlanExport, SlicerCurveIsTheTipsAndTheFiducialTheEntryPoint) {
  for (const std::string frame : {"", "LPS", "RAS"}) {
    const Planned p = planned(frame);
    const PlanExport e = read_plan_export("pl_x", p.request, p.result, p.scene);
    const ExportedFile file = export_plan(e, p.scene, ExportFormat::slicer);
    EXPECT_EQ(file.media_type, "application/json");
    EXPECT_EQ(file.suffix, ".mrk.json");
    const json doc = json::parse(file.content);
    EXPECT_NE(doc["@schema"].get<std::string>().find("markups-schema-v1.0.3.json"),
              std::string::npos);
    ASSERT_EQ(doc["markups"].size(), 2u);
    const json& curve = doc["markups"][0];
    const json& entry = doc["markups"][1];
    EXPECT_EQ(curve["type"], "Curve");
    EXPECT_EQ(entry["type"], "Fiducial");
    const std::string labelled = frame.empty() ? "LPS" : frame;  // unknown: as stored, said LPS
    for (const json* m : {&curve, &entry}) {
      EXPECT_EQ((*m)["coordinateSystem"], labelled);
      EXPECT_EQ((*m)["coordinateUnits"], "mm");
    }
    ASSERT_EQ(curve["controlPoints"].size(), e.trace.size());
    for (std::size_t i = 0; i < e.trace.size(); ++i) {
      const json& position = curve["controlPoints"][i]["position"];
      EXPECT_EQ(Vec3(position[0], position[1], position[2]), e.trace[i].tip);  // not converted
    }
    const json& at = entry["controlPoints"][0]["position"];
    EXPECT_EQ(Vec3(at[0], at[1], at[2]), p.request.entry_point);
    EXPECT_EQ(entry["controlPoints"][0]["label"], "entry_point");
    EXPECT_EQ(doc["mirsplan"]["coordinate_system"], frame.empty() ? "unknown" : frame);
    EXPECT_EQ(doc["mirsplan"].contains("note"), frame.empty());
  }
}

float float_at(const std::string& bytes, std::size_t at) {
  std::uint32_t bits = 0;
  for (int k = 0; k < 4; ++k) bits |= std::uint32_t(std::uint8_t(bytes[at + k])) << (8 * k);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The STL's triangles, corners joined where their float positions are equal.
TriangleMesh read_binary_stl(const std::string& bytes) {
  TriangleMesh mesh;
  std::map<std::array<float, 3>, int> index;
  const std::size_t count = std::uint8_t(bytes[80]) | std::uint8_t(bytes[81]) << 8 |
                            std::uint8_t(bytes[82]) << 16 |
                            std::size_t(std::uint8_t(bytes[83])) << 24;
  EXPECT_EQ(bytes.size(), 84 + 50 * count);
  for (std::size_t t = 0; t < count; ++t) {
    std::array<int, 3> corners;
    for (int c = 0; c < 3; ++c) {
      const std::size_t at = 84 + 50 * t + 12 + 12 * c;
      const std::array<float, 3> p{float_at(bytes, at), float_at(bytes, at + 4),
                                   float_at(bytes, at + 8)};
      const auto [it, added] = index.try_emplace(p, int(mesh.vertices.size()));
      if (added) mesh.vertices.push_back(Vec3(p[0], p[1], p[2]));
      corners[c] = it->second;
    }
    mesh.triangles.push_back(corners);
  }
  return mesh;
}

TEST(PlanExport, StlIsTheSweptVolumeClosedAndFacingOut) {
  const Planned p = planned("RAS");
  const PlanExport e = read_plan_export("pl_x", p.request, p.result, p.scene);
  const ExportedFile file = export_plan(e, p.scene, ExportFormat::stl);
  EXPECT_EQ(file.media_type, "model/stl");
  EXPECT_EQ(file.suffix, ".stl");
  EXPECT_EQ(file.content.substr(0, 10), "SPACE=RAS ");  // 3D Slicer's note
  const TriangleMesh mesh = read_binary_stl(file.content);
  ASSERT_GT(mesh.triangles.size(), 1000u);
  // Closed: every edge of the welded corners is used once each way.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, n] : uses) {
    ASSERT_EQ(n, 1);
    ASSERT_EQ(uses.count({edge.second, edge.first}), 1u);
  }
  // The core's mesh, rounded to floats: the same volume.
  const double exact = signed_volume(path_swept_volume(p.request.probe, p.request.entry_point,
                                                       e.control_points, kStlMaxTriangles));
  EXPECT_GT(exact, 0);
  EXPECT_NEAR(signed_volume(mesh), exact, 1e-5 * exact);
  // The normals face out: along the winding.
  const std::size_t t = mesh.triangles.size() / 2;
  const Vec3 n(float_at(file.content, 84 + 50 * t), float_at(file.content, 88 + 50 * t),
               float_at(file.content, 92 + 50 * t));
  const auto& tri = mesh.triangles[t];
  const Vec3 winding = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                           .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
  EXPECT_GT(n.dot(winding), 0);
  EXPECT_NEAR(n.norm(), 1.0, 1e-6);
}

TEST(PlanExport, StlWithoutAKnownFrameHasNoSpaceNote) {
  const Planned p = planned();
  const PlanExport e = read_plan_export("pl_x", p.request, p.result, p.scene);
  const std::string stl = swept_volume_stl(e, p.scene);
  EXPECT_EQ(stl.substr(0, 8), "mirsplan");
  EXPECT_EQ(stl.substr(0, 80).find("SPACE="), std::string::npos);
}

TEST(PlanExport, AResultThatIsNotOfThisPlanIsAnErrorAtItsPointer) {
  const Planned p = planned();
  json result = p.result;
  result.erase("trace");
  result["control_points"].erase(1);
  auto errors =
      validation_errors([&] { read_plan_export("x", p.request, result, p.scene, "/result"); });
  EXPECT_TRUE(has_error(errors, "/result/trace", "required"));
  EXPECT_TRUE(has_error(errors, "/result/control_points", "the request's degree 3 has 4"));
  result = p.result;
  result["trace"][0]["pd_by_object"]["spleen"] = 1.0;
  result["control_points"][0][0] = 6.0;
  errors = validation_errors([&] { read_plan_export("x", p.request, result, p.scene); });
  EXPECT_TRUE(has_error(errors, "/trace/0/pd_by_object/spleen", "no object of this name"));
  EXPECT_TRUE(has_error(errors, "/control_points", "not the request's start and goal"));
  errors = validation_errors([&] { read_plan_export("x", p.request, json::array(), p.scene); });
  EXPECT_TRUE(has_error(errors, "", "must be an object"));
}

}  // namespace
}  // namespace mirsplan::api

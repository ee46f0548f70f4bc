// Every optimiser the core knows is a valid `optimizer.method`, and
// api/openapi.yaml lists exactly those.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/optimizer.h>

#include "tests/support/api_test_scene.h"
#include "tests/support/test_paths.h"

namespace mirsplan::api {
namespace {

TEST(OptimizerMethods, EveryNameIsAcceptedInARequest) {
  const Scene scene = test::cube_scene();
  for (const std::string& name : optimizer_names()) {
    const json doc = {{"entry_point", {15, 5, 60}},
                      {"start", {15, 5, 12}},
                      {"goal", {25, 5, -5}},
                      {"optimizer", {{"method", name}}}};
    EXPECT_EQ(parse_plan_request(doc, scene).optimizer.method, name);
    EXPECT_NE(make_optimizer(name), nullptr) << name;
  }
}

// The names in the Optimizer schema's `method: enum: [...]`.
std::vector<std::string> openapi_methods() {
  const std::string yaml =
      mirsplan::test::read_file(mirsplan::test::source_dir() + "/api/openapi.yaml");
  const auto schema = yaml.find("\n    Optimizer:\n");
  const auto method = yaml.find("\n        method:\n", schema);
  const auto open = yaml.find("enum: [", method) + 7, close = yaml.find(']', open);
  EXPECT_NE(schema, std::string::npos);
  EXPECT_NE(method, std::string::npos);
  std::vector<std::string> names;
  std::string list = yaml.substr(open, close - open);
  for (std::size_t at = 0; at <= list.size();) {
    const auto comma = std::min(list.find(',', at), list.size());
    std::string name = list.substr(at, comma - at);
    name.erase(0, name.find_first_not_of(' '));
    names.push_back(name);
    at = comma + 1;
  }
  return names;
}

TEST(OptimizerMethods, OpenapiListsExactlyTheCoresNames) {
  EXPECT_EQ(openapi_methods(), optimizer_names());
}

}  // namespace
}  // namespace mirsplan::api

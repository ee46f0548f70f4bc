// The plan request (POST /v1/plans, `mirsplan plan`) against a fixed scene.
// An accepted request written back by plan_request_to_json must parse again
// to the same document: the server stores that form and runs from it.
#include <cstddef>
#include <cstdint>
#include <string>

#include <mirsplan/api/documents.h>

#include "api_checks.h"
#include "fixed_scene.h"

using namespace mirsplan;
using namespace mirsplan::api;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Scene& scene = fuzz::fixed_scene();
  const std::vector<std::string> extra = {"scene_id"};  // as the server names it
  PlanRequest request;
  try {
    request = parse_plan_request(parse_json_text(fuzz::text_of(data, size)), scene, extra);
  } catch (const ValidationError&) {
    return 0;
  }
  fuzz::expect_stable_round_trip(
      plan_request_to_json(request),
      [&](const json& doc) { return parse_plan_request(doc, scene, extra); },
      [](const PlanRequest& r) { return plan_request_to_json(r); }, "plan request");
  return 0;
}

// The evaluate request (POST /v1/scenes/{id}/evaluate) against a fixed scene;
// an accepted request round-trips through evaluate_request_to_json.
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
  EvaluateRequest request;
  try {
    request = parse_evaluate_request(parse_json_text(fuzz::text_of(data, size)), scene);
  } catch (const ValidationError&) {
    return 0;
  }
  fuzz::expect_stable_round_trip(
      evaluate_request_to_json(request),
      [&](const json& doc) { return parse_evaluate_request(doc, scene); },
      [](const EvaluateRequest& r) { return evaluate_request_to_json(r); }, "evaluate request");
  return 0;
}

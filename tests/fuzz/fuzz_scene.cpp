// The scene document, both ways the service reads it: the fast text reader
// (read_valid_scene_text) and the JSON tree (parse_json_text + parse_scene),
// then the hulls. Checked beyond "no crash": the fast reader accepts only what
// the tree path accepts, with the same spec bit for bit; an accepted spec
// written by scene_text is scene_to_json's dump and reads back as itself.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <mirsplan/api/documents.h>

#include "api_checks.h"

using namespace mirsplan;
using namespace mirsplan::api;
using fuzz::finding;

namespace {

// Hulls are built only for scenes this small: qhull on a large cloud is slow
// under ASan, and its size is not the point here (run.sh's -max_len keeps
// inputs below this anyway).
constexpr std::size_t kMaxBuildPoints = 4000;

std::size_t point_count(const SceneSpec& spec) {
  std::size_t n = 0;
  for (const ObjectSpec& o : spec.objects)
    for (const PartSpec& p : o.parts) n += p.points.size();
  return n;
}

void check_round_trip(const SceneSpec& spec) {
  const std::string text = scene_text(spec);
  if (text != scene_to_json(spec).dump()) finding("scene_text differs from scene_to_json().dump()");
  SceneSpec again;
  try {
    again = parse_scene(parse_json_text(text));
  } catch (const ValidationError& e) {
    finding("scene_text's output is rejected: " + format_errors(e.errors()) + "\n" + text);
  }
  if (!fuzz::same_spec(again, spec))
    finding("scene_text's output reads back differently:\n" + text);
  const std::optional<SceneSpec> fast = read_valid_scene_text(text);
  if (fast && !fuzz::same_spec(*fast, spec))
    finding("scene_text's output reads back differently through the fast reader:\n" + text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  const std::optional<SceneSpec> fast = read_valid_scene_text(text);
  std::optional<SceneSpec> tree;
  json doc;
  try {
    doc = parse_json_text(text);
    tree = parse_scene(doc);
  } catch (const ValidationError&) {
  }
  if (fast && !tree) finding("the fast reader accepts a document the tree path rejects");
  if (fast && !fuzz::same_spec(*fast, *tree))
    finding("the fast reader and the tree path read different specs");
  // parse_scene_text is the pair of them, as the server calls it.
  try {
    const SceneSpec spec = parse_scene_text(text);
    if (!tree || !fuzz::same_spec(spec, *tree))
      finding("parse_scene_text differs from the tree path");
  } catch (const ValidationError&) {
    if (tree) finding("parse_scene_text rejects a document the tree path accepts");
  }
  if (!tree) return 0;
  check_round_trip(*tree);
  if (point_count(*tree) > kMaxBuildPoints) return 0;
  // Both builds point a degenerate part out in the form the text gave it.
  const auto build_errors = [](auto&& build) -> std::string {
    try {
      (void)build();
      return "";
    } catch (const ValidationError& e) {
      return "rejected: " + format_errors(e.errors());
    }
  };
  const std::string from_tree = build_errors([&] { return build_scene(*tree, &doc); });
  const std::string from_text = build_errors([&] { return build_scene_from_text(*tree, text); });
  if (from_tree != from_text)
    finding("build_scene and build_scene_from_text disagree:\n" + from_tree + "\n" + from_text);
  return 0;
}

#include "documents/probe_document.h"

#include <memory>
#include <vector>

#include <mirsplan/penetration.h>

#include "documents/request_limits.h"
#include "json/json_reader.h"
#include "json/message_text.h"

namespace mirsplan::api {

namespace {

std::vector<std::string> shape_names() {
  std::vector<std::string> names;
  for (ProbeShape s : {ProbeShape::prism, ProbeShape::cylinder, ProbeShape::capsule}) {
    names.push_back(probe_shape_name(s));
  }
  return names;
}

}  // namespace

bool read_probe(const json& value, const std::string& pointer, ErrorList& errors,
                ProbeSpec* probe) {
  ObjectReader reader(value, pointer, errors, {"shape", "sides", "radius"});
  bool shape_known = true;
  if (const json* shape = reader.get("shape")) {
    const std::optional<std::string> name =
        read_choice(*shape, reader.pointer_to("shape"), errors, shape_names(), "probe shape");
    shape_known = name && parse_probe_shape(*name, &probe->shape);
  }
  if (const json* sides = reader.get("sides")) {
    if (shape_known && probe->shape != ProbeShape::prism) {
      errors.add(reader.pointer_to("sides"),
                 std::string("only a prism has sides, not a ") + probe_shape_name(probe->shape));
    } else if (auto n = read_integer(*sides, reader.pointer_to("sides"), errors, kMinSides,
                                     ProbeSpec::kMaxSides)) {
      probe->sides = static_cast<int>(*n);
    }
  }
  if (const json* radius = reader.get("radius")) {
    NumberLimits limits = greater_than(0.0);
    limits.max = kMaxProbeRadius;
    if (auto r = read_number(*radius, reader.pointer_to("radius"), errors, limits))
      probe->radius = *r;
  }
  return shape_known;
}

void read_engine(const json* value, const std::string& pointer, ErrorList& errors,
                 const ProbeShape* shape, std::string* engine) {
  if (value != nullptr) {
    std::optional<std::string> name =
        read_choice(*value, pointer, errors, engine_names(), "engine");
    if (!name) return;
    *engine = *name;
  }
  if (shape == nullptr) return;
  const std::unique_ptr<PenetrationEngine> made = make_engine(*engine);
  if (!made) {
    errors.add(pointer, "unknown engine; valid: " + quoted_list(engine_names()));
  } else if (!made->supports(*shape)) {
    errors.add(pointer, "engine \"" + *engine + "\" does not support the " +
                            probe_shape_name(*shape) + " probe");
  }
}

json probe_to_json(const ProbeSpec& probe) {
  json doc = {{"shape", probe_shape_name(probe.shape)}, {"radius", probe.radius}};
  // "sides" is only valid for a prism, so it is only written for one.
  if (probe.shape == ProbeShape::prism) doc["sides"] = probe.sides;
  return doc;
}

}  // namespace mirsplan::api

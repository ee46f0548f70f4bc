// The "probe" and "engine" fields, shared by plan and evaluate requests.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <mirsplan/probe.h>

#include "json/error_list.h"

namespace mirsplan::api {

// Reads a "probe" object at `pointer` over the defaults already in *probe.
// Returns false when the shape is unknown (so the engine check is skipped).
bool read_probe(const nlohmann::json& value, const std::string& pointer, ErrorList& errors,
                ProbeSpec* probe);
// Reads an engine name (when `value` is given) over *engine, then checks that
// the engine supports `shape`; errors at `pointer` either way.
void read_engine(const nlohmann::json* value, const std::string& pointer, ErrorList& errors,
                 const ProbeShape* shape, std::string* engine);
nlohmann::json probe_to_json(const ProbeSpec& probe);

}  // namespace mirsplan::api

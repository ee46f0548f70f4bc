// Per-object values in a result document, keyed by object name.
#pragma once

#include <vector>

#include <mirsplan/api/documents.h>

namespace mirsplan::api {

// {"liver": 1.2, ...}: every object, or with `sparse` only those above 0.
// Empty when the core gave no values (nothing was evaluated). Throws
// std::invalid_argument when the count is not the scene's object count.
json by_object(const std::vector<double>& values, const Scene& scene, bool sparse = false);

}  // namespace mirsplan::api

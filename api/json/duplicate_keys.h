// Finds keys that appear twice in one JSON object. nlohmann keeps the last
// silently, so {"degree": 3, "degree": 20} would plan degree 20 without a word.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <mirsplan/api/errors.h>

namespace mirsplan::api {

// Parses `text` like nlohmann::json::parse and collects one error per
// duplicated key, at the pointer of its second occurrence.
nlohmann::json parse_rejecting_duplicate_keys(const std::string& text,
                                              std::vector<FieldError>* errors);

}  // namespace mirsplan::api

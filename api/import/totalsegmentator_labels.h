// The label numbers of TotalSegmentator's `total` task, so a manifest may
// name a label ("colon") instead of giving its number (20).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mirsplan::api {

// The number of a `total` class by its TotalSegmentator name; nullopt for a
// name the table does not hold.
std::optional<int> totalsegmentator_label(const std::string& name);

// The names the table holds, in label order.
std::vector<std::string> totalsegmentator_label_names();
// The same, comma-separated, for an error message.
std::string totalsegmentator_label_list();

}  // namespace mirsplan::api

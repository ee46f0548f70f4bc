#include "import/totalsegmentator_labels.h"

#include <utility>

namespace mirsplan::api {
namespace {

// The abdominal classes of class_map["total"] in totalsegmentator/map_to_binary.py
// of github.com/wasserth/TotalSegmentator (TotalSegmentator v2: the same
// numbers in v2.0.0 and in v2.18.0, commit 0e65a448d557). TotalSegmentator
// v1 (class_map["total_v1"]) numbers alike only up to stomach (6): this table
// is for files of v2.
constexpr std::pair<const char*, int> kTotal[] = {
    {"spleen", 1},
    {"kidney_right", 2},
    {"kidney_left", 3},
    {"gallbladder", 4},
    {"liver", 5},
    {"stomach", 6},
    {"pancreas", 7},
    {"adrenal_gland_right", 8},
    {"adrenal_gland_left", 9},
    {"esophagus", 15},
    {"small_bowel", 18},
    {"duodenum", 19},
    {"colon", 20},
    {"urinary_bladder", 21},
    {"aorta", 52},
    {"inferior_vena_cava", 63},
    {"portal_vein_and_splenic_vein", 64},
    {"iliac_artery_left", 65},
    {"iliac_artery_right", 66},
    {"iliac_vena_left", 67},
    {"iliac_vena_right", 68},
};

}  // namespace

std::optional<int> totalsegmentator_label(const std::string& name) {
  for (const auto& [known, label] : kTotal) {
    if (name == known) return label;
  }
  return std::nullopt;
}

std::vector<std::string> totalsegmentator_label_names() {
  std::vector<std::string> names;
  for (const auto& entry : kTotal) names.emplace_back(entry.first);
  return names;
}

std::string totalsegmentator_label_list() {
  std::string list;
  for (const auto& entry : kTotal) {
    if (!list.empty()) list += ", ";
    list += entry.first;
  }
  return list;
}

}  // namespace mirsplan::api

#include "import/organ_presets.h"

#include <map>
#include <set>

namespace mirsplan::api {

std::optional<OrganPreset> organ_preset(const std::string& organ) {
  // Relative factors chosen by us, the values of the shipped HuBMAP scene:
  // solid, well-perfused organs and the ureters weigh more than the
  // compliant bowel; kidneys, ureters and the great vessels must not be
  // entered (max_penetration 0). See docs/import.md, "Organ presets".
  static const std::map<std::string, OrganPreset> presets = {
      {"liver", {2.0, 6.0}},
      {"gallbladder", {1.5, 2.0}},
      {"spleen", {4.0, 3.0}},
      {"pancreas", {4.0, 3.0}},
      {"kidney_left", {3.0, 0.0}},
      {"kidney_right", {3.0, 0.0}},
      {"stomach", {0.8, std::nullopt}},
      {"duodenum", {0.5, std::nullopt}},
      {"small_bowel", {0.5, std::nullopt}},
      {"small_intestine", {0.5, std::nullopt}},
      {"colon", {0.8, std::nullopt}},
      {"large_intestine", {0.8, std::nullopt}},
      {"urinary_bladder", {1.0, std::nullopt}},
      {"ureter_left", {5.0, 0.0}},
      {"ureter_right", {5.0, 0.0}},
      {"aorta", {5.0, 0.0}},
      {"inferior_vena_cava", {5.0, 0.0}},
      {"portal_vein_and_splenic_vein", {5.0, 0.0}},
  };
  const auto it = presets.find(organ);
  if (it == presets.end()) return std::nullopt;
  return it->second;
}

bool tubular_organ(const std::string& organ) {
  static const std::set<std::string> tubes = {
      "small_bowel",        "small_intestine",    "colon",
      "large_intestine",    "duodenum",           "esophagus",
      "ureter_left",        "ureter_right",       "aorta",
      "inferior_vena_cava", "superior_vena_cava", "iliac_artery_left",
      "iliac_artery_right", "iliac_vena_left",    "iliac_vena_right"};
  return tubes.count(organ) > 0;
}

}  // namespace mirsplan::api

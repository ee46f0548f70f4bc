// Stiffness and damage thresholds for organs a manifest may leave them out
// for. The values and where each comes from are listed in docs/import.md
// ("Organ presets"); a value in the manifest always wins.
#pragma once

#include <optional>
#include <string>

namespace mirsplan::api {

struct OrganPreset {
  double stiffness;
  std::optional<double> max_penetration;  // mm; absent: no threshold
};

// By organ name (TotalSegmentator's names and the HuBMAP scene's, e.g.
// "small_bowel" and "small_intestine"); nullopt for an organ not in the table.
std::optional<OrganPreset> organ_preset(const std::string& organ);

// Organs decomposed as tubes unless the manifest says otherwise: the bowel,
// the oesophagus, the ureters and the great vessels (TotalSegmentator's names
// and the HuBMAP scene's).
bool tubular_organ(const std::string& organ);

}  // namespace mirsplan::api

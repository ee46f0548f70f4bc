// The ten named organs of the synthetic abdomen, roughly where they sit in
// the HuBMAP male abdomen (frame: +x patient left, +y cranial, +z anterior,
// mm), as lobe templates varied a little per seed.
#pragma once

#include <vector>

#include "synthetic/lobe.h"

namespace mirsplan::synthetic {

struct LobeTemplate {
  Vec3 centre, semi_axes, euler;  // euler: degrees about x, then y, then z
};

struct OrganTemplate {
  const char* name;
  double stiffness;
  double max_penetration;  // < 0: none
  int keep_rank;           // for K < 10, the K lowest ranks are kept
  std::vector<LobeTemplate> lobes;
};

constexpr int kTargetOrgan = 5;  // kidney_left

// Roughly the HuBMAP male abdomen (the table and bounds of docs/import.md), with the stomach
// it lacks; the aorta is the vessel to avoid (max_penetration 0).
const std::vector<OrganTemplate>& anatomy();

// The template with a little individual variation: every seed gives another
// patient, but the same layout.
Organ make_anatomical_organ(const OrganTemplate& t, Rng& rng);

}  // namespace mirsplan::synthetic

#include <algorithm>

#include <mirsplan/penetration.h>

#include "engines/engines.h"

namespace mirsplan {

std::unique_ptr<PenetrationEngine> make_engine(const std::string& name) {
  if (name == "exact") return make_exact_engine();
  if (name == "ccd-epa") return make_ccd_epa_engine();
  if (name == "ccd-mpr") return make_ccd_mpr_engine();
  if (name == "reference") return make_reference_engine();
  return nullptr;
}

const std::vector<std::string>& engine_names() {
  static const std::vector<std::string> names = {"exact", "ccd-epa", "ccd-mpr", "reference"};
  return names;
}

bool may_overlap(const ProbePose& probe, const Part& part, double margin) {
  if (!probe.bounds().grown(margin).overlaps(part.bounds)) return false;
  // Distance from the part's centre to the probe's axis segment.
  const Vec3 offset = part.center - probe.entry();
  const double t = std::clamp(offset.dot(probe.axis()), 0.0, probe.length());
  const double distance = (offset - t * probe.axis()).norm();
  return distance <= part.radius + probe.radius() + margin;
}

}  // namespace mirsplan

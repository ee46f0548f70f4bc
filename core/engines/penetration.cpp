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
  return probe.axis_distance(part.center) <= part.radius + probe.radius() + margin;
}

}  // namespace mirsplan

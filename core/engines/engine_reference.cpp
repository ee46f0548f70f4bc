// The "reference" engine: the exact depth from the hull of the Minkowski
// difference (core/reference_depth.h). Prism only (a polytope), and slow:
// |prism vertices| x |hull vertices| points per query. For tests.
#include <stdexcept>
#include <vector>

#include <mirsplan/reference_depth.h>

#include "engines/engines.h"

namespace mirsplan {
namespace {

class ReferenceEngine final : public PenetrationEngine {
 public:
  const char* name() const override { return "reference"; }
  bool supports(ProbeShape shape) const override { return shape == ProbeShape::prism; }
  bool exact() const override { return true; }
  PenetrationResult penetration_depth(const ProbePose& probe, const Part& part) const override {
    if (probe.shape() != ProbeShape::prism)
      throw std::invalid_argument(
          std::string("the reference engine supports the prism probe only, not ") +
          probe_shape_name(probe.shape()));
    if (!may_overlap(probe, part)) return {};
    std::vector<Vec3> prism(probe.vertex_count());
    for (int i = 0; i < probe.vertex_count(); ++i) prism[i] = probe.vertex(i);
    PenetrationResult result;
    result.depth = reference_penetration_depth(prism, part.hull.vertices(), &result.normal);
    result.intersecting = result.depth > 0.0;
    return result;
  }
};

}  // namespace

std::unique_ptr<PenetrationEngine> make_reference_engine() {
  return std::make_unique<ReferenceEngine>();
}

}  // namespace mirsplan

// How far the convex model is from the organs it stands for, along a path
// (issue 28, item 4; docs/fidelity.md): at every pose, each organ's
// model depth PD_o (paper eq. 3) beside the signed distance of the probe
// body to the organ's true surface (its source mesh or labelmap), and the
// poses where they disagree.
#pragma once

#include <optional>
#include <vector>

#include <mirsplan/cost.h>
#include <mirsplan/probe.h>
#include <mirsplan/surface_distance.h>

namespace mirsplan {

// min over the probe body of the organ's signed distance: the clearance
// between them when positive, minus the depth of the probe's deepest point
// inside the organ when negative. Found by branch and bound over cells of
// the body (the signed distance is 1-Lipschitz), to within `tolerance` mm.
// When the probe is at least `cutoff` mm clear, returns a value >= cutoff
// (a lower bound of the clearance) without refining it.
double probe_body_distance(const ProbePose& pose, const SurfaceDistance& organ, double tolerance,
                           double cutoff);

struct FidelityOptions {
  double threshold = 0.5;   // mm: a disagreement is one by at least this much
  double tolerance = 0.05;  // mm: of every true distance
  double cutoff = 5.0;      // mm: a probe farther than this from an organ is only "clear"
};

// One pose's verdict on one organ.
enum class Agreement {
  contact,  // both say contact: model depth > 0, the probe inside the true organ
  clear,    // neither does: model depth 0, the probe outside the true organ
  graze,    // one says contact, the other is off by less than the threshold
  phantom,  // model depth > 0, the probe >= threshold clear of the true organ
  missed,   // the probe >= threshold inside the true organ, model depth 0
};
const char* agreement_name(Agreement agreement);

struct FidelityPair {
  int object = 0;              // index in the scene
  double model_depth = 0.0;    // PD_o, mm, unweighted
  double true_distance = 0.0;  // mm, negative inside (probe_body_distance)
  Agreement agreement = Agreement::contact;
};

struct FidelityPose {
  std::optional<double> u;
  Vec3 tip = Vec3::Zero();
  // The organs with a source that the model or the truth puts within the
  // cutoff of the probe, ascending by object; those farther are clear by both.
  std::vector<FidelityPair> pairs;
};

struct FidelityCounts {
  long pairs = 0;  // pose-organ pairs where the model or the truth says contact
  long phantom = 0;
  long missed = 0;
  double max_model_depth = 0.0;
  double max_true_depth = 0.0;  // the deepest the probe goes into the true organ
  double rate() const { return pairs > 0 ? double(phantom + missed) / pairs : 0.0; }
  void add(const FidelityCounts& other);
};

struct FidelityReport {
  std::vector<FidelityPose> poses;
  std::vector<FidelityCounts> by_object;  // one per scene object
  FidelityCounts total;
};

// `sources` has one entry per scene object: its true surface, or null for an
// object without one (not measured). Tips in trace order, u when known.
FidelityReport measure_fidelity(const CostFunction& cost,
                                const std::vector<const SurfaceDistance*>& sources,
                                const std::vector<Vec3>& tips,
                                const std::vector<std::optional<double>>& u,
                                const FidelityOptions& options = {});

}  // namespace mirsplan

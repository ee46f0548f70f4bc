// measure_fidelity (fidelity.h): the model's depth beside the truth, pose by
// pose and organ by organ, with the disagreements counted.
#include <algorithm>

#include <mirsplan/fidelity.h>

namespace mirsplan {

const char* agreement_name(Agreement agreement) {
  switch (agreement) {
    case Agreement::contact:
      return "contact";
    case Agreement::clear:
      return "clear";
    case Agreement::graze:
      return "graze";
    case Agreement::phantom:
      return "phantom";
    case Agreement::missed:
      return "missed";
  }
  return "contact";
}

void FidelityCounts::add(const FidelityCounts& other) {
  pairs += other.pairs;
  phantom += other.phantom;
  missed += other.missed;
  max_model_depth = std::max(max_model_depth, other.max_model_depth);
  max_true_depth = std::max(max_true_depth, other.max_true_depth);
}

namespace {

Agreement judge(double model_depth, double true_distance, double threshold) {
  const bool model = model_depth > 0, truth = true_distance < 0;
  if (model && truth) return Agreement::contact;
  if (!model && !truth) return Agreement::clear;
  if (model && true_distance >= threshold) return Agreement::phantom;
  if (!model && true_distance <= -threshold) return Agreement::missed;
  return Agreement::graze;
}

void count(const FidelityPair& pair, FidelityCounts& counts) {
  if (pair.agreement == Agreement::clear) return;
  ++counts.pairs;
  counts.phantom += pair.agreement == Agreement::phantom;
  counts.missed += pair.agreement == Agreement::missed;
  counts.max_model_depth = std::max(counts.max_model_depth, pair.model_depth);
  counts.max_true_depth = std::max(counts.max_true_depth, -pair.true_distance);
}

}  // namespace

FidelityReport measure_fidelity(const CostFunction& cost,
                                const std::vector<const SurfaceDistance*>& sources,
                                const std::vector<Vec3>& tips,
                                const std::vector<std::optional<double>>& u,
                                const FidelityOptions& options) {
  const std::size_t objects = cost.scene().objects().size();
  FidelityReport report;
  report.by_object.resize(objects);
  std::vector<double> depth(objects);
  for (std::size_t i = 0; i < tips.size(); ++i) {
    FidelityPose pose;
    pose.tip = tips[i];
    if (i < u.size()) pose.u = u[i];
    std::fill(depth.begin(), depth.end(), 0.0);
    cost.pose_cost(tips[i], depth.data());
    const ProbePose probe(cost.probe(), cost.entry_point(), tips[i]);
    for (std::size_t o = 0; o < objects; ++o) {
      if (!sources[o]) continue;
      FidelityPair pair;
      pair.object = static_cast<int>(o);
      pair.model_depth = depth[o];
      pair.true_distance =
          probe_body_distance(probe, *sources[o], options.tolerance, options.cutoff);
      if (pair.model_depth <= 0 && pair.true_distance >= options.cutoff) continue;
      pair.true_distance = std::min(pair.true_distance, options.cutoff);
      pair.agreement = judge(pair.model_depth, pair.true_distance, options.threshold);
      count(pair, report.by_object[o]);
      pose.pairs.push_back(pair);
    }
    report.poses.push_back(std::move(pose));
  }
  for (const FidelityCounts& c : report.by_object) report.total.add(c);
  return report;
}

}  // namespace mirsplan

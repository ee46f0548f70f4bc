// A part's convex hull as the decomposition needs it: its vertices, its facet
// planes (to cut vertical lines with) and its volume. Lighter than
// ConvexHull (no support tables); nullopt for points that span no volume.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <mirsplan/geometry.h>

namespace mirsplan::decomposition {

struct PartHull {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector4d> planes;  // (n, d): inside where n.x <= d, |n| = 1
  double volume = 0.0;
};

std::optional<PartHull> part_hull(const std::vector<Vec3>& points);
// Only the volume (0 when the points span none): ranks candidate cuts.
double hull_volume(const std::vector<Vec3>& points);

}  // namespace mirsplan::decomposition

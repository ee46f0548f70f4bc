// Lobes of the synthetic organs: ellipsoids, one convex part each, sampled on
// their surface. An organ is a union of lobes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mirsplan/scene.h>

#include "synthetic/portable_random.h"

namespace mirsplan::synthetic {

// Like the HuBMAP scene: coordinates to 0.01 mm.
double round_cents(double x);
Vec3 round_cents(const Vec3& p);

struct Lobe {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // columns: the lobe's axes in the world frame
  Vec3 semi_axes = Vec3::Ones();
};

// sum (q_k / (s_k + grow))^2 in the lobe's frame: <= 1 inside. Growing the
// axes gives an approximate clearance of `grow` mm; outside with grow >= 0 is
// always outside the lobe, and so outside the hull of its surface points.
double ellipsoid_level(const Lobe& lobe, const Vec3& p, double grow = 0.0);
// Half the lobe's axis-aligned extent along each world axis.
Vec3 half_extent(const Lobe& lobe);
double bounding_radius(const Lobe& lobe);
// The surface point whose outward normal is `normal` (unit).
Vec3 surface_point_with_normal(const Lobe& lobe, const Vec3& normal);

struct Organ {
  std::string name;
  double stiffness = 1.0;
  std::optional<double> max_penetration;
  std::vector<Lobe> lobes;
};

// The organ as a scene object: `points` surface points shared between its
// lobes by area, drawn from `rng`.
ObjectSpec to_object(const Organ& organ, int points, Rng& rng);
// The highest z of any lobe's extent.
double top_of(const std::vector<Organ>& organs);

}  // namespace mirsplan::synthetic

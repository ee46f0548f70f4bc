// The exact reference for penetration depth between two convex polytopes:
// PD = min over the facets of hull(B ⊖ A) of the facet's distance to the
// origin (0 when the origin is not inside), the hull built by qhull. Slow
// (|A|·|B| points): for the "reference" engine, `bench pd` and the tests.
#pragma once

#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

// PD of polytope A = hull(a) against polytope B = hull(b), and optionally the
// unit direction n along which A moves by PD to separate.
double reference_penetration_depth(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                   Vec3* normal = nullptr);

}  // namespace mirsplan

// The mass-spring lattice of one convex part (docs/model.md, "Tissue"): a
// body-centred cubic lattice of about `spacing` over the part, its
// tetrahedra kept where their centroids are inside the hull and the nodes
// just outside moved onto the hull's surface. Every edge of the tetrahedra is
// a spring, so the part keeps its shape and volume.
#pragma once

#include <vector>

#include <mirsplan/convex_hull.h>

#include "tissue/mass_spring.h"

namespace mirsplan {

struct PartLattice {
  SpringNetwork network;  // positions in metres
  int surface_nodes = 0;  // nodes [0, surface_nodes) are on the hull's surface
  double volume = 0;      // m^3, the tetrahedra's total
  int tetrahedra = 0;
};

// `spacing` in mm (> 0): each axis gets the whole number of cells nearest
// its extent over it; `stiffness` the springs' constant, N/m.
PartLattice build_part_lattice(const ConvexHull& hull, double spacing, double stiffness);

}  // namespace mirsplan

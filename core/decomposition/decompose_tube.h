// The tube decomposition (mirsplan/decomposition.h, OrganShape::tube).
#pragma once

#include <mirsplan/decomposition.h>

#include "decomposition/column_grid.h"

namespace mirsplan::decomposition {

// `mesh` faces outward, encloses out.volume, has surface `area` and `grid`
// measures it; fills in out's parts, excess, coverage, measured volume,
// centreline and sizes.
void decompose_tube(const TriangleMesh& mesh, double area, const ColumnGrid& grid,
                    const DecompositionOptions& options, Decomposition& out);

}  // namespace mirsplan::decomposition

// The generic organs of the synthetic abdomen: beyond the ten named ones,
// organs on a grid around their block, so that density stays constant as
// the organ count K grows.
#pragma once

#include <vector>

#include "synthetic/lobe.h"

namespace mirsplan::synthetic {

// A cell of the generic organs' grid: columns of kCellSize in x-y around the
// named block (x in [-150, 150], y in [0, 350]), nearest first, two layers in
// z each. The organs spread sideways, not in depth, so the probe from the
// anterior wall meets about the same organs whatever K is.
struct Cell {
  double x, y, z;
};

std::vector<Cell> generic_cells(int count);

// A generic organ: one lobe, or (every third) two or three overlapping ones,
// randomly oriented, kept below the named organs' top `z_top` so the wall
// stays put.
Organ make_generic_organ(int index, const Cell& cell, double z_top, Rng& rng);

}  // namespace mirsplan::synthetic

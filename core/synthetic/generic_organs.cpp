#include "synthetic/generic_organs.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

namespace mirsplan::synthetic {
namespace {

constexpr double kCellSize = 140;  // x-y pitch of the grid (mm)

}  // namespace

std::vector<Cell> generic_cells(int count) {
  std::vector<std::pair<int, int>> columns;
  int reach = 2;
  while (static_cast<int>(columns.size()) * 2 < count) {
    columns.clear();
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i)
        if (std::abs(i) > 1 || std::abs(j) > 1) columns.emplace_back(i, j);  // outside the block
    reach += 2;
  }
  std::stable_sort(columns.begin(), columns.end(), [](const auto& a, const auto& b) {
    const int da = a.first * a.first + a.second * a.second;
    const int db = b.first * b.first + b.second * b.second;
    return da != db ? da < db : a < b;
  });
  std::vector<Cell> cells;
  for (int s = 0; s < count; ++s) {
    const auto& c = columns[s / 2];
    cells.push_back({kCellSize * c.first, 175.0 + kCellSize * c.second, s % 2 == 0 ? -50.0 : 40.0});
  }
  return cells;
}

Organ make_generic_organ(int index, const Cell& cell, double z_top, Rng& rng) {
  Organ organ;
  organ.name = "organ_" + std::to_string(index + 1);
  organ.stiffness = std::round(uniform(rng, 0.5, 4.0) * 10.0) / 10.0;
  if (uniform01(rng) >= 1.0 / 3.0)
    organ.max_penetration = std::round(uniform(rng, 2.0, 8.0) * 2.0) / 2.0;
  const int lobe_count = index % 3 == 0 ? 2 + static_cast<int>(rng() % 2) : 1;
  for (int l = 0; l < lobe_count; ++l) {
    Lobe lobe;
    lobe.rotation = random_rotation(rng);
    for (int k = 0; k < 3; ++k)
      lobe.semi_axes[k] = uniform(rng, l == 0 ? 18.0 : 15.0, l == 0 ? 40.0 : 32.0);
    if (l > 0) {
      const Lobe& previous = organ.lobes.back();
      lobe.centre = previous.centre + 0.7 * previous.semi_axes.mean() * random_unit_vector(rng);
    }
    organ.lobes.push_back(lobe);
  }
  Box bounds = Box::empty();
  for (const Lobe& lobe : organ.lobes) {
    bounds.extend(lobe.centre - half_extent(lobe));
    bounds.extend(lobe.centre + half_extent(lobe));
  }
  Vec3 shift = Vec3(cell.x + uniform(rng, -20, 20), cell.y + uniform(rng, -20, 20),
                    cell.z + uniform(rng, -10, 10)) -
               bounds.center();
  shift.z() = std::min(shift.z(), z_top - bounds.max.z());
  for (Lobe& lobe : organ.lobes) lobe.centre += shift;
  return organ;
}

}  // namespace mirsplan::synthetic

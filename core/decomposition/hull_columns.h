// Convex hulls measured on a ColumnGrid's vertical lines: exact along each
// line, sampled in x and y, the way the decomposition reports its excess and
// coverage (docs/model.md, item 1).
#pragma once

#include <functional>
#include <vector>

#include "decomposition/column_grid.h"
#include "decomposition/part_hull.h"

namespace mirsplan::decomposition {

// The hull's z-interval on the vertical line through (x, y); empty if lo > hi.
Interval hull_interval(const PartHull& hull, double x, double y);

// Lengths along lines (multiply by spacing² for a volume).
struct LineMeasure {
  double covered = 0;  // of the organ, inside some hull
  double outside = 0;  // of the hulls, outside the organ
};

// Adds the union of `on_line` (intervals on column (i, j), sorted by lo).
void add_union(const ColumnGrid& grid, int i, int j, const std::vector<Interval>& on_line,
               LineMeasure& m);

// The hull's volume (mm³) inside and outside the organ.
struct HullVolumes {
  double inside = 0, outside = 0;
};
HullVolumes hull_volumes(const ColumnGrid& grid, const PartHull& hull);

struct UnionMeasure {
  double organ_volume = 0;  // mm³, on the lines
  double excess = 0;        // volume of the union outside the organ / organ volume
  double coverage = 0;      // fraction of the organ inside the union
};

// The union of hulls that may overlap one another.
UnionMeasure measure_union(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls);

// Calls visit(bottom, top) for each stretch of a line inside the organ that
// no hull holds.
void uncovered(const ColumnGrid& grid, const std::vector<const PartHull*>& hulls,
               const std::function<void(const Vec3&, const Vec3&)>& visit);

}  // namespace mirsplan::decomposition

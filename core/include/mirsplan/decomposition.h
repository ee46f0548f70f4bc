// Automatic convex decomposition of an organ (docs/model.md, item 1: an organ
// is the union of the convex hulls of its parts' points). The organ's bounding
// box is cut, one axis-aligned plane at a time, into cells; each part is the
// convex hull of one connected piece of the organ inside a cell, computed from
// exact points (the surface clipped to the cell, and the cell's corners that
// lie inside the organ), so the parts cover the organ by construction and
// never overlap. The cell whose hulls wrap the most empty space is cut next,
// by the plane that leaves the least, until the excess meets the goal or the
// part budget is spent.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include <mirsplan/mesh.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct DecompositionOptions {
  int max_parts = 32;        // at most this many parts
  double max_excess = 0.10;  // stop cutting once the excess is at most this
  // Spacing (mm) of the vertical lines the organ is measured on; 0 chooses
  // one from the organ's size and thickness (a quarter of volume / area, at
  // most 1/300 of its largest extent).
  double resolution = 0.0;
  // How many points sampled on the organ's surface rank the candidate cuts:
  // more choose better cuts, more slowly. The parts themselves are exact.
  int surface_points = 3000;
};

struct Decomposition {
  std::vector<PartSpec> parts;  // each part's points are its hull's vertices
  double volume = 0.0;          // mm³ of the organ, by the divergence theorem
  // Measured on vertical lines spaced `resolution` apart in x and y, each cut
  // exactly with the surface and with every hull:
  double measured_volume = 0.0;  // mm³ of the organ
  double excess = 0.0;           // volume of the hulls outside the organ / organ volume
  double coverage = 0.0;         // fraction of the organ's volume inside some hull
  double resolution = 0.0;
  std::size_t hull_vertices = 0;  // points over all parts
  // Vertical lines that cross the surface an unbalanced number of times in
  // and out: the surface is not closed there (measured with even-odd pairing).
  std::size_t open_lines = 0;
  std::size_t lines = 0;  // vertical lines that meet the organ
};

// The mesh cannot be decomposed: no volume (flat, or not a closed surface),
// or not finite. what() says why.
class DecompositionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Orientation does not matter (inward-facing meshes are handled); the mesh
// should be closed: small holes are tolerated and counted in open_lines.
Decomposition decompose(const TriangleMesh& mesh, const DecompositionOptions& options);

}  // namespace mirsplan

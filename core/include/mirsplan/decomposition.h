// Automatic convex decomposition of an organ (docs/model.md, item 1: an organ
// is the union of the convex hulls of its parts' points).
//
// A solid organ (OrganShape::solid): the organ's bounding
// box is cut, one axis-aligned plane at a time, into cells; each part is the
// convex hull of one connected piece of the organ inside a cell, computed from
// exact points (the surface clipped to the cell, and the cell's corners that
// lie inside the organ), so the parts cover the organ by construction and
// never overlap. The cell whose hulls wrap the most empty space is cut next,
// by the plane that leaves the least, until the excess meets the goal or the
// part budget is spent.
//
// A tube (OrganShape::tube: bowel, ureters, vessels) is cut across its
// centreline instead, into a chain of short convex segments (decompose_tube.cpp):
// its voxels' geodesic distance from one end, banded, gives the lengths of
// tube; each is cut from its neighbours by the plane through their interface
// across the centreline, and its part is the hull of the surface clipped
// between those planes, so loops that touch stay separate parts. A length is
// cut shorter (or across) while its hull wraps the most empty space, until
// the excess meets the goal or the part budget is spent.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include <mirsplan/mesh.h>
#include <mirsplan/scene.h>

namespace mirsplan {

enum class OrganShape { solid, tube };

struct DecompositionOptions {
  int max_parts = 0;         // at most this many parts; 0: 32 for a solid, 1024 for a tube
  double max_excess = 0.10;  // stop cutting once the excess is at most this
  // Spacing (mm) of the vertical lines the organ is measured on; 0 chooses
  // one from the organ's size and thickness (a quarter of volume / area, at
  // most 1/300 of its largest extent).
  double resolution = 0.0;
  // How many points sampled on the organ's surface rank the candidate cuts:
  // more choose better cuts, more slowly. The parts themselves are exact.
  int surface_points = 3000;
  OrganShape shape = OrganShape::solid;
  // Tubes: the length (mm of centreline) of the segments cutting starts
  // from; 0: the tube's thickness, 4 x volume / area (its diameter, for a
  // cylinder).
  double segment_length = 0.0;
};

// The part budget `options` gives for `shape` (max_parts, or its default).
int part_budget(const DecompositionOptions& options, OrganShape shape);

// A³ / (36 π V²) of a closed surface of area A and volume V: 1 for a ball,
// 2 l / (9 r) for a cylinder of length l much longer than its radius r.
// HuBMAP's solid organs lie at 1.7 to 4.6, its intestines and ureters at
// 14.7 to 349 (docs/import.md).
double slenderness(const TriangleMesh& mesh);
// An organ this slender or more is decomposed as a tube when its shape is
// not given (a cylinder about 22 diameters long).
constexpr double kTubeSlenderness = 10.0;

struct Decomposition {
  // Each part's points are its hull's vertices; a tube's parts follow its
  // centreline, piece by piece, from one end.
  std::vector<PartSpec> parts;
  OrganShape shape = OrganShape::solid;  // how it was decomposed
  double volume = 0.0;                   // mm³ of the organ, by the divergence theorem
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
  // Tubes only:
  double centreline_length = 0.0;  // mm, through the segments' centroids
  double segment_length = 0.0;     // mm, where cutting started
  double voxel_size = 0.0;         // mm, of the voxels the centreline was found on
  // mm³ of lumen inside a hollow tube's inner wall, counted as organ in
  // measured_volume, excess and coverage (0 for a tube without one).
  double lumen_volume = 0.0;
  // Coverage on lines at 0.77 x resolution, between the measuring lines:
  // those the tube's parts were patched on (docs/import.md).
  double coverage_between_lines = 0.0;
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

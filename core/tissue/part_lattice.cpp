#include "tissue/part_lattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace mirsplan {
namespace {

constexpr double kMetresPerMm = 1e-3;

// How far p lies outside the hull along its most violated facet (<= 0 inside).
double outside_by(const ConvexHull& hull, const Vec3& p, const HullFacet** worst = nullptr) {
  double most = -INFINITY;
  for (const HullFacet& f : hull.facets()) {
    const double d = f.normal.dot(p) - f.offset;
    if (d > most) {
      most = d;
      if (worst) *worst = &f;
    }
  }
  return most;
}

// Onto the hull's surface by repeated projection onto the most violated
// facet's plane: on a convex hull this ends on the surface, within 1e-9 mm.
Vec3 onto_hull(const ConvexHull& hull, Vec3 p) {
  for (int round = 0; round < 64; ++round) {
    const HullFacet* f = nullptr;
    const double d = outside_by(hull, p, &f);
    if (d <= 1e-9) break;
    p -= d * f->normal;
  }
  return p;
}

// The body-centred cubic lattice (Molino, Bridson, Teran and Fedkiw 2003): the
// corners of a grid of cells and their centres; a tetrahedron joins the
// centres of two face-neighbouring cells with an edge of their shared face.
// Its edges are all h or (√3/2) h long, so no spring is much shorter than
// another, and the lattice has the grid's mirror symmetries.
class BccLattice {
 public:
  BccLattice(const ConvexHull& hull, double spacing) : hull_(hull) {
    Box box = Box::empty();
    for (const Vec3& v : hull.vertices()) box.extend(v);
    for (int k = 0; k < 3; ++k) {
      const double extent = box.max[k] - box.min[k];
      cells_[k] = std::max(1, static_cast<int>(std::lround(extent / spacing)));
      step_[k] = extent / cells_[k];  // cells fit the bounds exactly
    }
    origin_ = box.min;
  }

  // Every tetrahedron whose centroid is in the hull (or on it), as node ids.
  std::vector<std::array<int, 4>> tetrahedra() {
    std::vector<std::array<int, 4>> kept;
    // Cells -1..n along each axis, so the centres just outside join the ones in.
    for (int i = -1; i <= cells_[0]; ++i)
      for (int j = -1; j <= cells_[1]; ++j)
        for (int l = -1; l <= cells_[2]; ++l)
          for (int axis = 0; axis < 3; ++axis) add_between({i, j, l}, axis, kept);
    return kept;
  }
  const std::vector<Vec3>& nodes() const { return nodes_; }

 private:
  using Index = std::array<int, 3>;

  Vec3 corner_position(const Index& c) const {
    return origin_ + Vec3(c[0] * step_[0], c[1] * step_[1], c[2] * step_[2]);
  }
  Vec3 centre_position(const Index& c) const {
    return corner_position(c) + 0.5 * Vec3(step_[0], step_[1], step_[2]);
  }
  int node(bool centre, const Index& c) {
    const auto key = std::make_pair(centre, c);
    const auto found = ids_.find(key);
    if (found != ids_.end()) return found->second;
    nodes_.push_back(centre ? centre_position(c) : corner_position(c));
    return ids_[key] = static_cast<int>(nodes_.size()) - 1;
  }
  // The four tetrahedra between cell c and its neighbour along `axis`.
  void add_between(const Index& c, int axis, std::vector<std::array<int, 4>>& kept) {
    Index next = c;
    ++next[axis];
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // The shared face's corners in order around it.
    std::array<Index, 4> face;
    for (int k = 0; k < 4; ++k) {
      face[k] = next;
      face[k][u] += (k == 1 || k == 2), face[k][v] += (k >= 2);
    }
    const Vec3 a = centre_position(c), b = centre_position(next);
    for (int k = 0; k < 4; ++k) {
      const Index &p = face[k], &q = face[(k + 1) % 4];
      const Vec3 centroid = 0.25 * (a + b + corner_position(p) + corner_position(q));
      if (outside_by(hull_, centroid) > 1e-9) continue;
      kept.push_back({node(true, c), node(true, next), node(false, p), node(false, q)});
    }
  }

  const ConvexHull& hull_;
  Index cells_{};
  Vec3 step_ = Vec3::Zero(), origin_ = Vec3::Zero();
  std::map<std::pair<bool, Index>, int> ids_;
  std::vector<Vec3> nodes_;
};

double tetrahedron_volume(const std::vector<Vec3>& x, const std::array<int, 4>& t) {
  return std::abs((x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]]))) / 6.0;
}

// Nodes on a face that only one tetrahedron has: the lattice's surface.
std::vector<bool> surface_of(const std::vector<std::array<int, 4>>& tets, std::size_t nodes) {
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != skip) f[n++] = t[k];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  std::vector<bool> surface(nodes, false);
  for (const auto& [f, count] : faces)
    if (count == 1)
      for (int v : f) surface[v] = true;
  return surface;
}

}  // namespace

PartLattice build_part_lattice(const ConvexHull& hull, double spacing, double stiffness) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("the lattice spacing must be > 0");
  BccLattice bcc(hull, spacing);
  const std::vector<std::array<int, 4>> tets = bcc.tetrahedra();
  std::vector<Vec3> x = bcc.nodes();
  for (Vec3& p : x) p = onto_hull(hull, p);  // the centres and corners just outside

  // Surface nodes first, each group in the order made.
  const std::vector<bool> surface = surface_of(tets, x.size());
  std::vector<int> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < x.size(); ++i)
      if (surface[i] == (pass == 0)) order.push_back(static_cast<int>(i));
  std::vector<int> renamed(x.size());
  for (std::size_t k = 0; k < order.size(); ++k) renamed[order[k]] = static_cast<int>(k);

  PartLattice lattice;
  lattice.surface_nodes = static_cast<int>(std::count(surface.begin(), surface.end(), true));
  lattice.tetrahedra = static_cast<int>(tets.size());
  std::set<std::array<int, 2>> edges;
  for (const auto& t : tets) {
    lattice.volume += tetrahedron_volume(x, t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = renamed[t[i]], b = renamed[t[j]];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
  }
  lattice.volume *= std::pow(kMetresPerMm, 3);
  for (int i : order) lattice.network.nodes.push_back(kMetresPerMm * x[i]);
  lattice.network.springs.assign(edges.begin(), edges.end());
  lattice.network.stiffness = stiffness;
  return lattice;
}

}  // namespace mirsplan

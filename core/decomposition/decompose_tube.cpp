#include "decomposition/decompose_tube.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "decomposition/hull_columns.h"
#include "decomposition/tube_nodes.h"
#include "decomposition/tube_part.h"
#include "decomposition/voxel_solid.h"

namespace mirsplan::decomposition {
namespace {

// Voxels across the tube's thickness: enough that a band's pieces follow
// the wall, few enough to stay cheap.
constexpr double kVoxelsAcross = 8.0;
// At most this many voxels (about 17 bytes each) over the organ's box.
constexpr double kMaxVoxels = 6.0e6;
// A triangle less of whose area than this share is held by parts is patched.
constexpr double kHeldGap = 1e-3;
// The spacing, relative to the measuring lines', of the lines that check
// coverage independently: not a simple fraction, so they fall between.
constexpr double kCheckSpacing = 0.77;
// A stretch of line no hull holds shorter than this many line spacings is
// left to the sampling's noise.
constexpr double kLineGap = 0.5;
// A split may lose at most this share of what the parts around it cover.
constexpr double kInsideLoss = 1e-3;
// A surface this much of which faces inward into its tube is hollow.
constexpr double kLumenShare = 0.02;

struct NodePart {
  std::optional<PartHull> hull;
  PartSurface held;         // the surface it holds
  std::vector<Vec3> extra;  // surface no cell's part reached (patch_gaps)
  double inside = 0;        // mm³ of the hull inside the organ
  double outside = 0;       // and outside it
  bool whole = false;       // no split of the node improves it
};

// The node of the labelled voxel nearest p, within two voxels; -1 if none.
int node_near(const TubeNodes& nodes, const Vec3& p) {
  const std::size_t v =
      nodes.solid().nearest(p, 2, [&](std::size_t u) { return nodes.label(u) >= 0; });
  return v == nodes.solid().size() ? -1 : nodes.label(v);
}

class TubeBuilder {
 public:
  TubeBuilder(const ColumnGrid& grid, const SurfaceIndex& surface, TubeNodes& nodes, double reach)
      : grid_(grid),
        surface_(surface),
        nodes_(nodes),
        reach_(reach),
        seen_(surface.mesh().triangles.size(), 0) {}

  void build_all() {
    parts_.assign(nodes_.nodes().size(), {});
    for (std::size_t k = 0; k < parts_.size(); ++k) rebuild(static_cast<int>(k));
  }

  // A node whose cell holds none of its own surface (a core that bands or
  // a split left inside the tube) has no part: it joins the neighbour it is
  // most linked to, whose cell then reaches its surface.
  void adopt_orphans() {
    for (int round = 0; round < 8; ++round) {
      bool merged = false;
      for (std::size_t k = 0; k < parts_.size(); ++k) {
        if (parts_[k].hull || nodes_.nodes()[k].voxels.empty()) continue;
        const int into = nodes_.most_linked(static_cast<int>(k));
        if (into < 0) continue;
        std::vector<int> near = nodes_.neighbours(static_cast<int>(k));
        nodes_.merge(static_cast<int>(k), into);
        for (int j : near) rebuild(j);
        merged = true;
      }
      if (!merged) return;
    }
  }

  // Surface that no part holds (where cells and the surface's pieces
  // disagree, the pieces of a triangle add up to less than the triangle):
  // its triangle's corners join the part of the node it belongs to.
  void patch_gaps() {
    const TriangleMesh& mesh = surface_.mesh();
    std::vector<double> held(mesh.triangles.size(), 0.0);
    for (const NodePart& p : parts_)
      for (const auto& [t, area] : p.held) held[t] += area;
    std::vector<int> patched;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const double area = 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                    .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                                    .norm();
      if (held[t] >= (1 - kHeldGap) * area) continue;
      const std::size_t home = surface_.home(static_cast<int>(t));
      if (home == nodes_.solid().size() || nodes_.label(home) < 0) continue;
      const int k = nodes_.label(home);
      for (int c : tri) parts_[k].extra.push_back(mesh.vertices[c]);
      patched.push_back(k);
    }
    rebuild_each(patched);
  }

  // Organ that no hull holds on the measuring lines (where a cell's planes
  // cut a bend the hulls of the lengths on either side miss a wedge): the
  // ends of each such stretch join the part of the node whose voxels hold
  // it, so the hulls cover what the lines see.
  void patch_lines() {
    std::vector<int> patched;
    uncovered(grid_, hulls_in_order(), [&](const Vec3& bottom, const Vec3& top) {
      if ((top - bottom).norm() < kLineGap * grid_.spacing()) return;
      const int k = node_near(nodes_, 0.5 * (bottom + top));
      if (k < 0) return;
      parts_[k].extra.push_back(bottom);
      parts_[k].extra.push_back(top);
      patched.push_back(k);
    });
    rebuild_each(patched);
  }

  std::size_t part_count() const {
    std::size_t n = 0;
    for (const NodePart& p : parts_) n += p.hull ? 1 : 0;
    return n;
  }
  double outside() const {
    double total = 0;
    for (const NodePart& p : parts_) total += p.outside;
    return total;
  }

  // Splits the node whose hull leaves the most outside, the better of the
  // two ways when that lowers the outside within the budget; else marks it
  // whole. False when no node is left to split.
  bool split_worst(std::size_t budget) {
    int worst = -1;
    for (std::size_t k = 0; k < parts_.size(); ++k)
      if (!parts_[k].whole && parts_[k].outside > 0 &&
          (worst < 0 || parts_[k].outside > parts_[worst].outside))
        worst = static_cast<int>(k);
    if (worst < 0) return false;
    double best_gain = 0;
    int best = -1;
    const SplitBy ways[2] = {SplitBy::distance, SplitBy::clusters};
    for (int w = 0; w < 2; ++w) {
      const double gain = try_split(worst, ways[w], budget, false);
      if (gain > best_gain) best_gain = gain, best = w;
    }
    if (best < 0)
      parts_[worst].whole = true;
    else
      try_split(worst, ways[best], budget, true);
    return true;
  }

  // The parts in chain order.
  std::vector<const PartHull*> hulls_in_order() const {
    std::vector<const PartHull*> out;
    for (int k : nodes_.chain_order())
      if (parts_[k].hull) out.push_back(&*parts_[k].hull);
    return out;
  }

 private:
  // The plane halfway between the centroids of nodes k and j, across the
  // line between them: where several lengths of tube meet, such planes
  // (those of the centroids' Voronoi diagram) leave no gap, as planes
  // through each pair's interface would. From the lower-numbered node, so that both sides share it
  // exactly; inside is k's side.
  HalfSpace plane(int k, int j) const {
    const int a = std::min(k, j), b = std::max(k, j);
    const Vec3& ca = nodes_.nodes()[a].centroid;
    const Vec3& cb = nodes_.nodes()[b].centroid;
    const Vec3 n = (cb - ca).normalized();
    HalfSpace s{n, n.dot(0.5 * (ca + cb))};
    if (k == b) s.normal = -s.normal, s.offset = -s.offset;
    return s;
  }

  // Each node of `ks` once.
  void rebuild_each(std::vector<int> ks) {
    std::sort(ks.begin(), ks.end());
    ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
    for (int k : ks) rebuild(k);
  }

  void rebuild(int k) {
    NodePart& p = parts_[k];
    std::vector<Vec3> extra = std::move(p.extra);
    p = NodePart{};
    p.extra = std::move(extra);
    if (nodes_.nodes()[k].voxels.empty()) return;
    std::vector<HalfSpace> cell;
    for (int j : nodes_.neighbours(k))
      if ((nodes_.nodes()[j].centroid - nodes_.nodes()[k].centroid).norm() > 0)
        cell.push_back(plane(k, j));
    p.hull = tube_part(surface_, nodes_, k, cell, reach_, p.extra, p.held, seen_, ++epoch_);
    if (!p.hull) return;
    const HullVolumes v = hull_volumes(grid_, *p.hull);
    p.inside = v.inside, p.outside = v.outside;
  }

  // Splits node k `how`, rebuilding it and its neighbours; returns how much
  // less lies outside (0 if nothing split or the budget would be exceeded).
  // Keeps the split when `keep`, else restores everything.
  double try_split(int k, SplitBy how, std::size_t budget, bool keep) {
    // The split changes k and the cells of the nodes near it, no other.
    std::vector<int> near = nodes_.neighbours(k);
    near.push_back(k);
    std::vector<std::pair<int, NodePart>> saved;
    double old_outside = 0, old_inside = 0;
    for (int a : near) {
      saved.emplace_back(a, parts_[a]);
      old_outside += parts_[a].outside, old_inside += parts_[a].inside;
    }
    const std::size_t old_size = parts_.size();
    const TubeNode before = nodes_.nodes()[k];
    const std::vector<int> made = nodes_.split(k, how);
    if (made.size() < 2) return 0;
    near.insert(near.end(), made.begin() + 1, made.end());
    parts_.resize(nodes_.nodes().size());
    double new_outside = 0, new_inside = 0;
    bool every_part = true;  // no node left without a part
    for (int a : near) {
      rebuild(a);
      new_outside += parts_[a].outside, new_inside += parts_[a].inside;
      every_part = every_part && parts_[a].hull;
    }
    // A split that uncovers organ (a node whose cell holds none of its
    // surface) does not count as one that wraps less.
    const bool valid =
        every_part && new_inside >= (1 - kInsideLoss) * old_inside && part_count() <= budget;
    const double gain = valid ? old_outside - new_outside : 0;
    if (!keep) {
      nodes_.undo_split(before, made);
      parts_.resize(old_size);
      for (auto& [a, part] : saved) parts_[a] = std::move(part);
    }
    return gain;
  }

  const ColumnGrid& grid_;
  const SurfaceIndex& surface_;
  TubeNodes& nodes_;
  double reach_;  // how far beyond its voxels' box a part may reach
  std::vector<NodePart> parts_;
  std::vector<unsigned> seen_;
  unsigned epoch_ = 0;
};

// Lengths of `segment` (grown if that many would not fit the budget).
std::unique_ptr<TubeNodes> tube_nodes(const VoxelSolid& solid, double& segment,
                                      std::size_t budget) {
  std::unique_ptr<TubeNodes> nodes;
  for (int attempt = 0; attempt < 8; ++attempt) {
    nodes = std::make_unique<TubeNodes>(solid, segment);
    const double count = static_cast<double>(nodes->nodes().size());
    if (count <= static_cast<double>(budget)) break;
    segment *= 1.1 * count / static_cast<double>(budget);
  }
  if (nodes->nodes().empty())
    throw DecompositionError("the tube is thinner than its voxels (" + std::to_string(solid.h()) +
                             " mm)");
  return nodes;
}

// The triangles of a hollow tube's inner wall: those that face the centroid
// of the length of tube they lie on (the outer wall faces away from it).
// Empty when they are less than kLumenShare of the surface: no lumen.
std::vector<char> inner_wall(const TriangleMesh& mesh, const SurfaceIndex& surface,
                             const TubeNodes& nodes) {
  std::vector<char> inner(mesh.triangles.size(), 0);
  double inner_area = 0, area = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3 normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    area += 0.5 * normal.norm();
    const std::size_t home = surface.home(static_cast<int>(t));
    if (home == nodes.solid().size() || nodes.label(home) < 0) continue;
    const Vec3 middle = (a + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    if ((nodes.nodes()[nodes.label(home)].centroid - middle).dot(normal) > 0) {
      inner[t] = 1;
      inner_area += 0.5 * normal.norm();
    }
  }
  if (inner_area < kLumenShare * area) inner.clear();
  return inner;
}

}  // namespace

void decompose_tube(const TriangleMesh& mesh, double area, const ColumnGrid& wall_grid,
                    const DecompositionOptions& options, Decomposition& out) {
  // 4 V / A: a solid cylinder's diameter, about half a hollow one's.
  const double thickness = 4.0 * out.volume / area;
  // Lengths of half the tube's diameter to start from.
  double segment = options.segment_length > 0 ? options.segment_length : 0.5 * thickness;
  const Vec3 extent = bounds(mesh).extent();
  const double h = std::max({std::min(thickness, 2 * segment) / kVoxelsAcross,
                             std::cbrt(extent.prod() / kMaxVoxels), 1e-6 * extent.maxCoeff()});
  const std::size_t budget = static_cast<std::size_t>(part_budget(options, OrganShape::tube));

  // A hollow tube (a bowel modelled with its wall and lumen) is decomposed
  // and measured with its lumen filled: a probe in the lumen has gone
  // through the wall. The first pass on the wall finds the inner wall.
  auto solid = std::make_unique<VoxelSolid>(mesh, h);
  std::unique_ptr<TubeNodes> nodes = tube_nodes(*solid, segment, budget);
  auto surface = std::make_unique<SurfaceIndex>(mesh, *solid);
  ColumnGrid grid = wall_grid;
  const std::vector<char> inner = inner_wall(mesh, *surface, *nodes);
  if (!inner.empty()) {
    if (!(options.segment_length > 0)) segment = thickness;
    grid.fill_gaps(inner);
    surface.reset();
    nodes.reset();
    solid = std::make_unique<VoxelSolid>(mesh, h, &inner);
    nodes = tube_nodes(*solid, segment, budget);
    surface = std::make_unique<SurfaceIndex>(mesh, *solid);
  }

  TubeBuilder builder(grid, *surface, *nodes, segment + 2 * h);
  builder.build_all();
  builder.adopt_orphans();
  const double target = options.max_excess * grid.volume();
  for (std::size_t round = 0; round < 4 * budget; ++round) {
    if (builder.outside() <= target || builder.part_count() >= budget) break;
    if (!builder.split_worst(budget)) break;
  }

  // The merges of adopt_orphans leave the cells around the node each joins
  // as they were: every cell again, from the final centroids.
  builder.build_all();
  builder.patch_gaps();
  builder.patch_lines();
  const std::vector<const PartHull*> hulls = builder.hulls_in_order();
  if (hulls.empty())
    throw DecompositionError("the surface encloses no volume (it is flat or not closed)");
  const UnionMeasure m = measure_union(grid, hulls);
  out.measured_volume = m.organ_volume;
  out.excess = m.excess;
  out.coverage = m.coverage;
  // The line patch makes the hulls hold what the measuring lines see; lines
  // at another spacing, falling between them, check that independently.
  ColumnGrid between(mesh, kCheckSpacing * grid.spacing());
  if (!inner.empty()) between.fill_gaps(inner);
  out.coverage_between_lines = measure_union(between, hulls).coverage;
  out.lumen_volume = grid.volume() - wall_grid.volume();
  for (const PartHull* hull : hulls) {
    out.hull_vertices += hull->vertices.size();
    out.parts.push_back(PartSpec{hull->vertices});
  }
  out.shape = OrganShape::tube;
  out.centreline_length = nodes->centreline_length();
  out.segment_length = segment;
  out.voxel_size = h;
}

}  // namespace mirsplan::decomposition

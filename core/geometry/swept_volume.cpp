// The probe's swept volume as a mesh (swept_volume.h): the union's signed
// distance on a sparse grid, then marching tetrahedra.
//
// The grid holds, at every point within two cells of the union, the exact
// minimum over the poses of probe_signed_distance (each pose is written only
// into the blocks of points within radius + 2 cells of its axis, which holds
// every point it is within 2 cells of). An edge of the grid that crosses the
// surface has both ends within sqrt(3) cells of it (the distance is
// 1-Lipschitz), so every value an interpolation reads is exact; deeper
// points keep only their sign. Points without a block are outside.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <mirsplan/swept_volume.h>

#include "geometry/probe_distance.h"

namespace mirsplan {
namespace {

constexpr int kBlock = 8;  // grid points along a block's side
constexpr int kBlockPoints = kBlock * kBlock * kBlock;
constexpr int kBias = 1 << 19;               // grid coordinates are 20-bit signed
constexpr std::size_t kMaxBlocks = 1 << 19;  // 1 GiB of floats at most
constexpr float kOutside = std::numeric_limits<float>::max();

using Block = std::array<float, kBlockPoints>;
using Index = std::array<int, 3>;

std::uint64_t pack(const Index& i) {
  return std::uint64_t(i[0] + kBias) << 40 | std::uint64_t(i[1] + kBias) << 20 |
         std::uint64_t(i[2] + kBias);
}

Index unpack(std::uint64_t key) {
  const auto part = [key](int shift) { return int((key >> shift) & ((1u << 20) - 1)) - kBias; };
  return {part(40), part(20), part(0)};
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// A value that is not 0 nor closer to it than `epsilon`: no grid point lies
// on the surface, so no triangle collapses onto one (positions are stored as
// floats; a thousandth of a cell keeps them apart).
float away_from_zero(double f, double epsilon) {
  if (f >= 0 && f < epsilon) return float(epsilon);
  if (f < 0 && f > -epsilon) return float(-epsilon);
  return float(f);
}

class DistanceGrid {
 public:
  DistanceGrid(const Vec3& origin, double cell) : origin_(origin), cell_(cell) {}

  Vec3 point(const Index& i) const { return origin_ + cell_ * Vec3(i[0], i[1], i[2]); }
  double cell() const { return cell_; }
  const Block* block(const Index& b) const {
    const auto it = blocks_.find(pack(b));
    return it == blocks_.end() ? nullptr : &it->second;
  }
  std::vector<Index> sorted_blocks() const {
    std::vector<std::uint64_t> keys;
    keys.reserve(blocks_.size());
    for (const auto& entry : blocks_) keys.push_back(entry.first);
    std::sort(keys.begin(), keys.end());
    std::vector<Index> out;
    out.reserve(keys.size());
    for (std::uint64_t key : keys) out.push_back(unpack(key));
    return out;
  }

  void add_pose(const ProbePose& pose) {
    const double reach = pose.radius() + 2.0 * cell_;
    Box box = Box::empty();
    box.extend(pose.entry()), box.extend(pose.tip());
    box = box.grown(reach);
    Index lo, hi;
    for (int a = 0; a < 3; ++a) {
      const double from = std::floor((box.min[a] - origin_[a]) / cell_);
      const double to = std::ceil((box.max[a] - origin_[a]) / cell_);
      if (!(from > -kBias + kBlock && to < kBias - kBlock))
        throw std::invalid_argument("swept volume: the path spans too many grid cells");
      lo[a] = floor_div(int(from), kBlock), hi[a] = floor_div(int(to), kBlock);
    }
    const ProbeDistance distance(pose);
    const double half_diagonal = 0.5 * std::sqrt(3.0) * (kBlock - 1) * cell_;
    const Vec3 to_centre = Vec3::Constant(0.5 * (kBlock - 1) * cell_);
    Index b;
    for (b[0] = lo[0]; b[0] <= hi[0]; ++b[0])
      for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1])
        for (b[2] = lo[2]; b[2] <= hi[2]; ++b[2]) {
          const Index first{b[0] * kBlock, b[1] * kBlock, b[2] * kBlock};
          if (pose.axis_distance(point(first) + to_centre) > reach + half_diagonal) continue;
          const auto [it, added] = blocks_.try_emplace(pack(b));
          if (added) {
            if (blocks_.size() > kMaxBlocks)
              throw std::invalid_argument("swept volume: more than " + std::to_string(kMaxBlocks) +
                                          " grid blocks; use a larger cell");
            it->second.fill(kOutside);
          }
          write_pose(pose, distance, first, it->second);
        }
  }

 private:
  // min(value, distance to the pose) at the block's points, skipping those
  // the pose cannot lower (its distance is at least the axis distance minus
  // the radius) and those already deeper than two cells.
  void write_pose(const ProbePose& pose, const ProbeDistance& distance, const Index& first,
                  Block& values) const {
    const double deep = -2.0 * cell_;
    int at = 0;
    for (int x = 0; x < kBlock; ++x)
      for (int y = 0; y < kBlock; ++y)
        for (int z = 0; z < kBlock; ++z, ++at) {
          const float current = values[at];
          if (current <= deep) continue;
          const Vec3 p = point({first[0] + x, first[1] + y, first[2] + z});
          if (pose.axis_distance(p) - pose.radius() >= current) continue;
          const double f = distance(p);
          if (f < current) values[at] = away_from_zero(f, 1e-3 * cell_);
        }
  }

  Vec3 origin_;
  double cell_;
  std::unordered_map<std::uint64_t, Block> blocks_;
};

// The 6 tetrahedra of a cube along its main diagonal, corners numbered by
// bits (1: +x, 2: +y, 4: +z), each positively oriented. Each runs 0 -> 7
// through corners that differ by one axis at a time, so every edge joins a
// corner to one whose bits include it.
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7},
                                   {0, 5, 1, 7}, {0, 3, 2, 7}, {0, 6, 4, 7}};

bool even(const std::array<int, 4>& order) {
  int inversions = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) inversions += order[a] > order[b];
  return inversions % 2 == 0;
}

class Mesher {
 public:
  explicit Mesher(const DistanceGrid& grid) : grid_(grid) {}

  TriangleMesh run() {
    for (const Index& b : grid_.sorted_blocks()) block(b);
    return std::move(mesh_);
  }

 private:
  static constexpr int kSide = kBlock + 1;  // a block's points and the next block's first

  // The block's cells: the block's values and its +x/+y/+z neighbours' first layer.
  void block(const Index& b) {
    std::array<float, kSide * kSide * kSide> values;
    bool inside = false, outside = false;
    for (int x = 0; x < kSide; ++x)
      for (int y = 0; y < kSide; ++y)
        for (int z = 0; z < kSide; ++z) {
          const Index g{b[0] * kBlock + x, b[1] * kBlock + y, b[2] * kBlock + z};
          const Index nb{b[0] + x / kBlock, b[1] + y / kBlock, b[2] + z / kBlock};
          const Block* values_of = grid_.block(nb);
          const float f =
              values_of
                  ? (*values_of)[((g[0] - nb[0] * kBlock) * kBlock + (g[1] - nb[1] * kBlock)) *
                                     kBlock +
                                 (g[2] - nb[2] * kBlock)]
                  : kOutside;
          values[(x * kSide + y) * kSide + z] = f;
          (f < 0 ? inside : outside) = true;
        }
    if (!inside || !outside) return;
    for (int x = 0; x < kBlock; ++x)
      for (int y = 0; y < kBlock; ++y)
        for (int z = 0; z < kBlock; ++z) {
          std::array<float, 8> corner;
          int in = 0;
          for (int c = 0; c < 8; ++c) {
            corner[c] = values[((x + (c & 1)) * kSide + y + (c >> 1 & 1)) * kSide + z + (c >> 2)];
            in += corner[c] < 0;
          }
          if (in == 0 || in == 8) continue;
          const Index base{b[0] * kBlock + x, b[1] * kBlock + y, b[2] * kBlock + z};
          for (const auto& t : kTetrahedra) tetrahedron(base, t, corner);
        }
  }

  // The surface vertex on the edge between cube corners ca and cb, shared by
  // every tetrahedron with that edge: keyed, and interpolated, from its
  // lower end, so each asks for the same point.
  int vertex(const Index& base, int ca, int cb, const std::array<float, 8>& f) {
    if ((ca & cb) != ca) std::swap(ca, cb);
    const Index low{base[0] + (ca & 1), base[1] + (ca >> 1 & 1), base[2] + (ca >> 2)};
    const std::uint64_t key = pack(low) << 3 | std::uint64_t(ca ^ cb);
    const auto [it, added] = index_.try_emplace(key, int(mesh_.vertices.size()));
    if (added) {
      const Index high{base[0] + (cb & 1), base[1] + (cb >> 1 & 1), base[2] + (cb >> 2)};
      const double t = double(f[ca]) / (double(f[ca]) - double(f[cb]));
      const Vec3 a = grid_.point(low);
      mesh_.vertices.push_back(a + t * (grid_.point(high) - a));
    }
    return it->second;
  }

  // The piece of the surface in one positively oriented tetrahedron, facing
  // out. An even permutation keeps the orientation: with the inside corner
  // first, the triangle on its three edges faces away from it; with two
  // inside corners first, the quad e(0,2) e(0,3) e(1,3) e(1,2) faces out.
  void tetrahedron(const Index& base, const int (&t)[4], const std::array<float, 8>& f) {
    std::array<int, 4> in_first;
    int in = 0;
    for (int k = 0; k < 4; ++k)
      if (f[t[k]] < 0) in_first[in++] = k;
    if (in == 0 || in == 4) return;
    for (int k = 0, out = in; k < 4; ++k)
      if (f[t[k]] >= 0) in_first[out++] = k;
    std::array<int, 4> order = in_first;
    if (in == 3) std::rotate(order.begin(), order.begin() + 3, order.end());  // the outside first
    if (!even(order)) std::swap(order[2], order[3]);  // keeps the inside/outside split
    int c[4];
    for (int k = 0; k < 4; ++k) c[k] = t[order[k]];
    const auto e = [&](int a, int b) { return vertex(base, c[a], c[b], f); };
    if (in == 1) return add(e(0, 1), e(0, 2), e(0, 3));
    if (in == 3) return add(e(0, 1), e(0, 3), e(0, 2));
    const int q0 = e(0, 2), q1 = e(0, 3), q2 = e(1, 3), q3 = e(1, 2);
    add(q0, q1, q2);
    add(q0, q2, q3);
  }

  void add(int a, int b, int c) { mesh_.triangles.push_back({a, b, c}); }

  const DistanceGrid& grid_;
  TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, int> index_;
};

}  // namespace

TriangleMesh swept_volume(const ProbeSpec& probe, const Vec3& entry, const std::vector<Vec3>& tips,
                          double cell) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw std::invalid_argument("swept volume: the cell must be a positive length");
  DistanceGrid grid(entry, cell);
  for (const Vec3& tip : tips) grid.add_pose(ProbePose(probe, entry, tip));
  return Mesher(grid).run();
}

TriangleMesh path_swept_volume(const ProbeSpec& probe, const Vec3& entry,
                               const std::vector<Vec3>& control_points, double max_triangles) {
  const double finest = default_sweep_cell(probe);
  const double cell =
      sweep_cell(probe, entry, sweep_tips(control_points, 2 * finest), max_triangles);
  return swept_volume(probe, entry, sweep_tips(control_points, 2 * cell), cell);
}

}  // namespace mirsplan

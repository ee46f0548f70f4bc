// The organ as voxels, for following a tube along its length: a voxel is
// inside when its centre is (measured on lines along x, y and z with
// ColumnGrid), and two neighbours are linked only when the organ joins them
// inside: face neighbours when the segment between their centres stays in one
// interval of the line through both, diagonal neighbours when every face link
// of the little box they span is there. So two loops that touch without
// merging stay apart however close they lie.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <mirsplan/mesh.h>

namespace mirsplan::decomposition {

class VoxelSolid {
 public:
  // `mesh` faces outward; voxels of edge `h` cover its bounding box. With
  // `inner` (one entry a triangle, see ColumnGrid::fill_gaps), a lumen
  // behind the marked triangles is inside too.
  VoxelSolid(const TriangleMesh& mesh, double h, const std::vector<char>* inner = nullptr);

  int n(int axis) const { return n_[axis]; }
  double h() const { return h_; }
  std::size_t size() const { return steps_.size(); }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  void coordinates(std::size_t v, int& i, int& j, int& k) const;
  Vec3 centre(std::size_t v) const;
  // The voxel whose cell holds p, clamped to the grid.
  std::size_t voxel_at(const Vec3& p) const;

  bool inside(std::size_t v) const { return (inside_[v] & kInside) != 0; }
  // Bit s of the 26 steps (kSteps) when voxel v is linked to v + step s.
  std::uint32_t steps(std::size_t v) const { return steps_[v]; }

  struct Step {
    int di, dj, dk;
    double length;  // in voxels: 1, sqrt 2 or sqrt 3
  };
  static const Step kSteps[26];
  std::size_t neighbour(std::size_t v, int s) const;  // v must have step s
  // The voxel nearest p that `accept` takes, among those within `reach`
  // voxels (on each axis) of the one holding p; size() when there is none.
  template <typename Accept>
  std::size_t nearest(const Vec3& p, int reach, Accept accept) const {
    int i, j, k;
    coordinates(voxel_at(p), i, j, k);
    std::size_t best = size();
    double best_d = INFINITY;
    for (int c = std::max(0, k - reach); c <= std::min(n_[2] - 1, k + reach); ++c)
      for (int b = std::max(0, j - reach); b <= std::min(n_[1] - 1, j + reach); ++b)
        for (int a = std::max(0, i - reach); a <= std::min(n_[0] - 1, i + reach); ++a) {
          const std::size_t v = index(a, b, c);
          if (!accept(v)) continue;
          const double d = (centre(v) - p).squaredNorm();
          if (d < best_d) best_d = d, best = v;
        }
    return best;
  }
  // Calls visit(s, u) for every voxel u that voxel v is linked to by step s.
  template <typename Visit>
  void for_each_link(std::size_t v, Visit visit) const {
    const std::uint32_t mask = steps_[v];
    for (int s = 0; s < 26; ++s)
      if (mask & (1u << s)) visit(s, neighbour(v, s));
  }

 private:
  static constexpr std::uint8_t kInside = 8;  // bits 0-2: linked to the +x, +y, +z neighbour
  double h_;
  Vec3 origin_;  // centre of voxel (0, 0, 0)
  int n_[3];
  std::vector<std::uint8_t> inside_;
  std::vector<std::uint32_t> steps_;
};

}  // namespace mirsplan::decomposition

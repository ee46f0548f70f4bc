#include "decomposition/voxel_solid.h"

#include <algorithm>
#include <cmath>

#include "decomposition/column_grid.h"

namespace mirsplan::decomposition {
namespace {

// The mesh with its axes turned so that `axis` is vertical: (y, z, x) puts x
// up, (z, x, y) puts y up. Both are rotations, so the mesh still faces outward.
TriangleMesh turned(const TriangleMesh& mesh, int axis) {
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) {
    const Vec3 p = v;
    v = axis == 0 ? Vec3(p.y(), p.z(), p.x()) : Vec3(p.z(), p.x(), p.y());
  }
  return out;
}

VoxelSolid::Step step(int di, int dj, int dk) {
  return {di, dj, dk, std::sqrt(static_cast<double>(di * di + dj * dj + dk * dk))};
}

}  // namespace

const VoxelSolid::Step VoxelSolid::kSteps[26] = {
    step(-1, -1, -1), step(0, -1, -1), step(1, -1, -1), step(-1, 0, -1), step(0, 0, -1),
    step(1, 0, -1),   step(-1, 1, -1), step(0, 1, -1),  step(1, 1, -1),  step(-1, -1, 0),
    step(0, -1, 0),   step(1, -1, 0),  step(-1, 0, 0),  step(1, 0, 0),   step(-1, 1, 0),
    step(0, 1, 0),    step(1, 1, 0),   step(-1, -1, 1), step(0, -1, 1),  step(1, -1, 1),
    step(-1, 0, 1),   step(0, 0, 1),   step(1, 0, 1),   step(-1, 1, 1),  step(0, 1, 1),
    step(1, 1, 1)};

VoxelSolid::VoxelSolid(const TriangleMesh& mesh, double h, const std::vector<char>* inner) : h_(h) {
  const Box box = bounds(mesh);
  // As ColumnGrid lays out its lines: the first a quarter voxel inside the box.
  for (int a = 0; a < 3; ++a) {
    origin_[a] = box.min[a] + 0.25 * h;
    n_[a] = static_cast<int>(std::floor((box.max[a] - (box.min[a] - 0.25 * h)) / h)) + 1;
  }
  inside_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);

  // Along each axis: the voxels each interval holds, and which of them it links.
  for (int axis : {2, 0, 1}) {
    const TriangleMesh up = axis == 2 ? TriangleMesh{} : turned(mesh, axis);
    ColumnGrid grid(axis == 2 ? mesh : up, h);
    if (inner) grid.fill_gaps(*inner);
    const int a0 = (axis + 1) % 3, a1 = (axis + 2) % 3;  // the grid's x and y
    int c[3];
    for (int b = 0; b < grid.ny(); ++b)
      for (int a = 0; a < grid.nx(); ++a)
        for (const Interval* v = grid.begin(a, b); v != grid.end(a, b); ++v) {
          c[a0] = a, c[a1] = b;
          const int first = std::max(0, static_cast<int>(std::ceil((v->lo - origin_[axis]) / h)));
          const int last =
              std::min(n_[axis] - 1, static_cast<int>(std::floor((v->hi - origin_[axis]) / h)));
          for (int m = first; m <= last; ++m) {
            c[axis] = m;
            std::uint8_t& bits = inside_[index(c[0], c[1], c[2])];
            if (axis == 2) bits |= kInside;
            if (m < last) bits |= static_cast<std::uint8_t>(1u << axis);
          }
        }
  }

  // A link needs both ends inside (by the vertical lines, which decide inside).
  steps_.assign(inside_.size(), 0);
  auto linked = [&](int i, int j, int k, int axis) {
    int e[3] = {i, j, k};
    ++e[axis];
    return (inside_[index(i, j, k)] & (1u << axis)) && (inside_[index(e[0], e[1], e[2])] & kInside);
  };
  for (int k = 0; k < n_[2]; ++k)
    for (int j = 0; j < n_[1]; ++j)
      for (int i = 0; i < n_[0]; ++i) {
        if (!(inside_[index(i, j, k)] & kInside)) continue;
        std::uint32_t mask = 0;
        for (int s = 0; s < 26; ++s) {
          const Step& d = kSteps[s];
          const int lo[3] = {std::min(i, i + d.di), std::min(j, j + d.dj), std::min(k, k + d.dk)};
          const int hi[3] = {std::max(i, i + d.di), std::max(j, j + d.dj), std::max(k, k + d.dk)};
          if (lo[0] < 0 || lo[1] < 0 || lo[2] < 0 || hi[0] >= n_[0] || hi[1] >= n_[1] ||
              hi[2] >= n_[2])
            continue;
          // Every voxel of the box from lo to hi inside, and every face link
          // between them (so that a step and its reverse agree).
          bool ok = true;
          for (int z = lo[2]; z <= hi[2] && ok; ++z)
            for (int y = lo[1]; y <= hi[1] && ok; ++y)
              for (int x = lo[0]; x <= hi[0] && ok; ++x)
                ok = (inside_[index(x, y, z)] & kInside) && (x == hi[0] || linked(x, y, z, 0)) &&
                     (y == hi[1] || linked(x, y, z, 1)) && (z == hi[2] || linked(x, y, z, 2));
          if (ok) mask |= 1u << s;
        }
        steps_[index(i, j, k)] = mask;
      }
}

void VoxelSolid::coordinates(std::size_t v, int& i, int& j, int& k) const {
  i = static_cast<int>(v % n_[0]);
  j = static_cast<int>((v / n_[0]) % n_[1]);
  k = static_cast<int>(v / (static_cast<std::size_t>(n_[0]) * n_[1]));
}

Vec3 VoxelSolid::centre(std::size_t v) const {
  int i, j, k;
  coordinates(v, i, j, k);
  return origin_ + h_ * Vec3(i, j, k);
}

std::size_t VoxelSolid::voxel_at(const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<int>(std::lround((p[a] - origin_[a]) / h_)), 0, n_[a] - 1);
  return index(c[0], c[1], c[2]);
}

std::size_t VoxelSolid::neighbour(std::size_t v, int s) const {
  const Step& d = kSteps[s];
  const std::ptrdiff_t offset = d.di + static_cast<std::ptrdiff_t>(n_[0]) *
                                           (d.dj + static_cast<std::ptrdiff_t>(n_[1]) * d.dk);
  return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + offset);
}

}  // namespace mirsplan::decomposition

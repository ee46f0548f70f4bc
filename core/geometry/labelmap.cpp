#include <algorithm>
#include <climits>
#include <stdexcept>
#include <string>

#include <mirsplan/labelmap.h>

namespace mirsplan {
namespace {

void check_size(const Labelmap& map) {
  std::int64_t count = 1;
  for (std::int64_t d : map.dims) {
    if (d < 0) throw std::invalid_argument("labelmap: negative dimension");
    count *= d;
  }
  if (static_cast<std::int64_t>(map.labels.size()) != count) {
    throw std::invalid_argument("labelmap: " + std::to_string(map.labels.size()) + " labels for " +
                                std::to_string(count) + " voxels");
  }
}

// The smallest index box holding every voxel of `label`; empty when none does.
struct IndexBox {
  std::int64_t lo[3] = {INT64_MAX, INT64_MAX, INT64_MAX};
  std::int64_t hi[3] = {-1, -1, -1};
  bool empty() const { return hi[0] < lo[0]; }
};

IndexBox label_box(const Labelmap& map, std::int32_t label) {
  IndexBox box;
  const std::int32_t* p = map.labels.data();
  for (std::int64_t k = 0; k < map.dims[2]; ++k) {
    for (std::int64_t j = 0; j < map.dims[1]; ++j, p += map.dims[0]) {
      const std::int32_t* first = std::find(p, p + map.dims[0], label);
      if (first == p + map.dims[0]) continue;
      const std::int64_t last = map.dims[0] - 1 -
                                (std::find(std::make_reverse_iterator(p + map.dims[0]),
                                           std::make_reverse_iterator(p), label) -
                                 std::make_reverse_iterator(p + map.dims[0]));
      box.lo[0] = std::min(box.lo[0], static_cast<std::int64_t>(first - p));
      box.hi[0] = std::max(box.hi[0], last);
      box.lo[1] = std::min(box.lo[1], j);
      box.hi[1] = std::max(box.hi[1], j);
      box.lo[2] = std::min(box.lo[2], k);
      box.hi[2] = std::max(box.hi[2], k);
    }
  }
  return box;
}

}  // namespace

std::int64_t label_voxel_count(const Labelmap& map, std::int32_t label) {
  check_size(map);
  return std::count(map.labels.begin(), map.labels.end(), label);
}

TriangleMesh label_surface(const Labelmap& map, std::int32_t label) {
  check_size(map);
  TriangleMesh mesh;
  const IndexBox box = label_box(map, label);
  if (box.empty()) return mesh;

  const std::int64_t nx = map.dims[0], ny = map.dims[1], nz = map.dims[2];
  const auto inside = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && map.at(i, j, k) == label;
  };

  // Corner (a, b, c) of the lattice is the index-space point (a, b, c) - 0.5:
  // voxel (i, j, k) spans corners i..i+1, j..j+1, k..k+1. A voxel layer k
  // touches only corner planes k and k+1, so two planes of vertex ids (over
  // the label's box) index the corners and the map is read once.
  const std::int64_t cx = box.hi[0] - box.lo[0] + 2, cy = box.hi[1] - box.lo[1] + 2;
  const std::int64_t corner_count = cx * cy * (box.hi[2] - box.lo[2] + 2);
  std::vector<int> lower(static_cast<std::size_t>(cx * cy), -1);
  std::vector<int> upper(lower.size(), -1);
  std::int64_t plane_of_lower = box.lo[2];

  const Eigen::Matrix4d& m = map.voxel_to_world;
  const auto corner = [&](std::int64_t a, std::int64_t b, std::int64_t c) {
    std::vector<int>& plane = c == plane_of_lower ? lower : upper;
    int& id = plane[static_cast<std::size_t>((a - box.lo[0]) + cx * (b - box.lo[1]))];
    if (id < 0) {
      if (mesh.vertices.size() >= static_cast<std::size_t>(INT_MAX)) {
        throw std::length_error("label_surface: more than 2^31 vertices");
      }
      id = static_cast<int>(mesh.vertices.size());
      const Eigen::Vector4d world =
          m * Eigen::Vector4d(static_cast<double>(a) - 0.5, static_cast<double>(b) - 0.5,
                              static_cast<double>(c) - 0.5, 1.0);
      mesh.vertices.push_back(world.head<3>());
    }
    return id;
  };
  // A face as four corners, counter-clockwise seen from outside in index space.
  const auto quad = [&](int v0, int v1, int v2, int v3) {
    mesh.triangles.push_back({v0, v1, v2});
    mesh.triangles.push_back({v0, v2, v3});
  };
  mesh.vertices.reserve(static_cast<std::size_t>(std::min<std::int64_t>(corner_count, 1 << 20)));

  for (std::int64_t k = box.lo[2]; k <= box.hi[2]; ++k) {
    for (std::int64_t j = box.lo[1]; j <= box.hi[1]; ++j) {
      for (std::int64_t i = box.lo[0]; i <= box.hi[0]; ++i) {
        if (map.at(i, j, k) != label) continue;
        const std::int64_t a = i, b = j, c = k, a1 = i + 1, b1 = j + 1, c1 = k + 1;
        if (!inside(i - 1, j, k))
          quad(corner(a, b, c), corner(a, b, c1), corner(a, b1, c1), corner(a, b1, c));
        if (!inside(i + 1, j, k))
          quad(corner(a1, b, c), corner(a1, b1, c), corner(a1, b1, c1), corner(a1, b, c1));
        if (!inside(i, j - 1, k))
          quad(corner(a, b, c), corner(a1, b, c), corner(a1, b, c1), corner(a, b, c1));
        if (!inside(i, j + 1, k))
          quad(corner(a, b1, c), corner(a, b1, c1), corner(a1, b1, c1), corner(a1, b1, c));
        if (!inside(i, j, k - 1))
          quad(corner(a, b, c), corner(a, b1, c), corner(a1, b1, c), corner(a1, b, c));
        if (!inside(i, j, k + 1))
          quad(corner(a, b, c1), corner(a1, b, c1), corner(a1, b1, c1), corner(a, b1, c1));
      }
    }
    // Plane k+1 becomes the lower one of the next layer.
    std::swap(lower, upper);
    std::fill(upper.begin(), upper.end(), -1);
    plane_of_lower = k + 1;
  }

  // A mirroring affine turns the index-space orientation inside out.
  if (m.topLeftCorner<3, 3>().determinant() < 0) flip_orientation(mesh);
  return mesh;
}

}  // namespace mirsplan

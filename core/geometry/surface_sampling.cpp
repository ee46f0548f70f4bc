#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <mirsplan/surface_sampling.h>

namespace mirsplan {

namespace {

using CellKey = std::array<long long, 3>;

struct Cell {
  Vec3 point_sum = Vec3::Zero();
  double weight = 0.0;
  Vec3 normal_sum = Vec3::Zero();
  Vec3 best = Vec3::Zero();
  double best_distance = INFINITY;
};

// Every edge in exactly two triangles: a closed surface, whose winding the
// signed volume can check.
bool is_closed(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  return !edges.empty() &&
         std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

// Calls visit(point, weight, unit outward normal) for a regular barycentric
// grid of points on every triangle, about `step` mm apart, each carrying an
// equal share of its triangle's area.
template <class Visit>
void for_each_sample(const TriangleMesh& mesh, double step, double orientation,
                     const std::optional<SamplingRegion>& region, Visit&& visit) {
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twice_area = cross.norm();
    if (!(twice_area > 0.0) || !std::isfinite(twice_area)) continue;
    if (region) {
      const Vec3 centroid = (a + b + c) / 3.0;
      const double reach =
          std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
      if ((centroid - region->center).norm() > region->radius + reach) continue;
    }
    const Vec3 normal = orientation * cross / twice_area;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / step)));
    const double weight = 0.5 * twice_area / ((n + 1) * (n + 2) / 2);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 p =
            a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a);
        if (region && (p - region->center).norm() > region->radius) continue;
        visit(p, weight, normal);
      }
    }
  }
}

}  // namespace

std::vector<SurfacePoint> sample_surface(const TriangleMesh& mesh, double spacing,
                                         const std::optional<SamplingRegion>& region) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("spacing must be a positive number of mm");
  const auto count = static_cast<long long>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i < 0 || i >= count)
        throw std::invalid_argument("triangle index " + std::to_string(i) + " out of range");
  const double orientation = is_closed(mesh) && signed_volume(mesh) < 0.0 ? -1.0 : 1.0;
  // Four samples a cube edge: every cube the surface crosses gets some.
  const double step = spacing / 4.0;
  const auto key_of = [spacing](const Vec3& p) {
    return CellKey{static_cast<long long>(std::floor(p.x() / spacing)),
                   static_cast<long long>(std::floor(p.y() / spacing)),
                   static_cast<long long>(std::floor(p.z() / spacing))};
  };
  std::map<CellKey, Cell> cells;
  for_each_sample(mesh, step, orientation, region, [&](const Vec3& p, double w, const Vec3& n) {
    Cell& cell = cells[key_of(p)];
    cell.point_sum += w * p;
    cell.weight += w;
    cell.normal_sum += w * n;
  });
  for_each_sample(mesh, step, orientation, region, [&](const Vec3& p, double, const Vec3&) {
    Cell& cell = cells[key_of(p)];
    const double d = (p - cell.point_sum / cell.weight).squaredNorm();
    if (d < cell.best_distance) {
      cell.best_distance = d;
      cell.best = p;
    }
  });
  std::vector<SurfacePoint> points;
  points.reserve(cells.size());
  for (const auto& [key, cell] : cells) {
    const double length = cell.normal_sum.norm();
    if (!(length > 0.0)) continue;  // opposite sheets cancel: no direction to trust
    points.push_back({cell.best, cell.normal_sum / length});
  }
  return points;
}

}  // namespace mirsplan

#include "tests/support/mesh_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <map>
#include <sstream>

namespace mirsplan::testing_support {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>(v >> (8 * b) & 0xff));
}

void put_float(std::string& out, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(out, bits);
}

}  // namespace

TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertices.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                            c & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh sphere_mesh(double radius, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh m;
  for (const auto& v : std::initializer_list<Vec3>{{-1, t, 0},
                                                   {1, t, 0},
                                                   {-1, -t, 0},
                                                   {1, -t, 0},
                                                   {0, -1, t},
                                                   {0, 1, t},
                                                   {0, -1, -t},
                                                   {0, 1, -t},
                                                   {t, 0, -1},
                                                   {t, 0, 1},
                                                   {-t, 0, -1},
                                                   {-t, 0, 1}})
    m.vertices.push_back(v.normalized() * radius);
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized() * radius);
      return middle[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : m.triangles) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = finer;
  }
  return m;
}

TriangleMesh tube_mesh(const std::function<Vec3(double)>& centre, double radius, int rings,
                       int sides, const Vec3& up, bool loop) {
  TriangleMesh m;
  const int count = loop ? rings : rings + 1;  // a loop's last ring is its first
  for (int r = 0; r < count; ++r) {
    const double s = static_cast<double>(r) / rings, ds = 1e-4;
    const Vec3 tangent =
        (centre(std::min(1.0, s + ds)) - centre(std::max(0.0, s - ds))).normalized();
    const Vec3 u = (up - up.dot(tangent) * tangent).normalized();
    const Vec3 v = tangent.cross(u);
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      m.vertices.push_back(centre(s) + radius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  auto at = [&](int r, int k) { return (r % count) * sides + (k % sides); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < sides; ++k) {
      m.triangles.push_back({at(r, k), at(r + 1, k), at(r + 1, k + 1)});
      m.triangles.push_back({at(r, k), at(r + 1, k + 1), at(r, k + 1)});
    }
  if (!loop) {
    const int first = static_cast<int>(m.vertices.size());
    m.vertices.push_back(centre(0));
    m.vertices.push_back(centre(1));
    for (int k = 0; k < sides; ++k) {
      m.triangles.push_back({first, at(0, k), at(0, k + 1)});
      m.triangles.push_back({first + 1, at(rings, k + 1), at(rings, k)});
    }
  }
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

std::string binary_stl(const TriangleMesh& mesh, const std::string& header) {
  std::string out = header;
  out.resize(80, '\0');
  put_u32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int n = 0; n < 3; ++n) put_float(out, 0.0f);
    for (int c : t)
      for (int a = 0; a < 3; ++a) put_float(out, static_cast<float>(mesh.vertices[c][a]));
    out += std::string(2, '\0');
  }
  return out;
}

std::string ascii_stl(const TriangleMesh& mesh, const std::string& name) {
  std::ostringstream out;
  out.precision(9);  // every float exactly
  out << "solid " << name << "\n";
  for (const auto& t : mesh.triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int c : t) {
      const Vec3& p = mesh.vertices[c];
      out << "      vertex " << static_cast<float>(p.x()) << " " << static_cast<float>(p.y()) << " "
          << static_cast<float>(p.z()) << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

}  // namespace mirsplan::testing_support

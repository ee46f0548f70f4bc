// The probe's swept volume as a binary STL (plan_export.h).
#include <cstdint>
#include <cstring>
#include <string>

#include <mirsplan/api/plan_export.h>
#include <mirsplan/swept_volume.h>

namespace mirsplan::api {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xff);
}

void put_float(std::string& out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits);
}

// The 80-byte header: 3D Slicer's SPACE note first, when the frame is known
// (without one Slicer reads an STL as LPS), then what the file is.
std::string header(const PlanExport& plan, const Scene& scene) {
  std::string text;
  if (!scene.coordinate_system().empty()) text = "SPACE=" + scene.coordinate_system() + " ";
  text += "mirsplan swept volume of " + plan.name + ", mm";
  text.resize(80, ' ');
  return text;
}

}  // namespace

std::string swept_volume_stl(const PlanExport& plan, const Scene& scene) {
  const TriangleMesh mesh =
      path_swept_volume(plan.probe, plan.entry_point, plan.control_points, kStlMaxTriangles);
  std::string out = header(plan, scene);
  out.reserve(84 + 50 * mesh.triangles.size());
  put_u32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 normal = (b - a).cross(c - a).normalized();  // zero for a degenerate triangle
    for (const Vec3& v : {normal, a, b, c})
      for (int k = 0; k < 3; ++k) put_float(out, v[k]);
    out += std::string(2, '\0');  // the attribute byte count
  }
  return out;
}

}  // namespace mirsplan::api

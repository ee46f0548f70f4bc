// The probe (docs/model.md, item 2): a rigid body whose axis runs from
// the fixed entry point E (the trocar) to the tip T. A right prism with `sides`
// faces and circumradius `radius`, an exact cylinder, or a capsule.
#pragma once

#include <array>
#include <string>

#include <mirsplan/geometry.h>

namespace mirsplan {

enum class ProbeShape { prism, cylinder, capsule };

const char* probe_shape_name(ProbeShape shape);
bool parse_probe_shape(const std::string& name, ProbeShape* shape);

struct ProbeSpec {
  ProbeShape shape = ProbeShape::prism;
  int sides = 10;       // prism only, 3..kMaxSides
  double radius = 2.5;  // mm; circumradius of the prism
  static constexpr int kMaxSides = 64;
};

// One pose of the probe: the body spans entry..tip. Cheap to construct (no heap).
class ProbePose {
 public:
  ProbePose(const ProbeSpec& spec, const Vec3& entry, const Vec3& tip);

  ProbeShape shape() const { return shape_; }
  double radius() const { return radius_; }
  const Vec3& entry() const { return entry_; }
  const Vec3& tip() const { return tip_; }
  const Vec3& axis() const { return axis_; }  // unit, entry -> tip
  double length() const { return length_; }

  // Prism only: the 2*sides vertices, entry cap first (k = 0..n-1), then tip cap.
  int vertex_count() const { return vertex_count_; }
  const Vec3& vertex(int i) const { return vertices_[i]; }

  // Support mapping: a point of the probe maximising d.x.
  Vec3 support(const Vec3& d) const;
  // Support of the axis segment only (the capsule's core).
  Vec3 segment_support(const Vec3& d) const;
  Box bounds() const { return bounds_; }
  Vec3 center() const { return 0.5 * (entry_ + tip_); }
  // The distance from p to the axis segment entry..tip.
  double axis_distance(const Vec3& p) const;

 private:
  ProbeShape shape_;
  double radius_;
  Vec3 entry_, tip_, axis_, u_, v_;
  double length_;
  int vertex_count_ = 0;
  std::array<Vec3, 2 * ProbeSpec::kMaxSides> vertices_;
  Box bounds_;
};

}  // namespace mirsplan

#include <algorithm>
#include <array>
#include <cmath>

#include <mirsplan/probe.h>

namespace mirsplan {

const char* probe_shape_name(ProbeShape shape) {
  switch (shape) {
    case ProbeShape::prism:
      return "prism";
    case ProbeShape::cylinder:
      return "cylinder";
    case ProbeShape::capsule:
      return "capsule";
  }
  return "prism";
}

bool parse_probe_shape(const std::string& name, ProbeShape* shape) {
  for (ProbeShape s : {ProbeShape::prism, ProbeShape::cylinder, ProbeShape::capsule})
    if (name == probe_shape_name(s)) return *shape = s, true;
  return false;
}

namespace {

// cos and sin of 2πk/n for every prism the spec allows, computed once: a
// pose is built for every evaluation, and its sines were a tenth of a plan's
// time on a scene of many small parts. The same expression as before, so the
// vertices are the same to the bit.
struct Ring {
  std::array<double, ProbeSpec::kMaxSides> cos{}, sin{};
};
const Ring& ring(int n) {
  static const std::array<Ring, ProbeSpec::kMaxSides + 1> rings = [] {
    std::array<Ring, ProbeSpec::kMaxSides + 1> all{};
    for (int sides = 3; sides <= ProbeSpec::kMaxSides; ++sides)
      for (int k = 0; k < sides; ++k) {
        const double angle = 2.0 * M_PI * k / sides;
        all[sides].cos[k] = std::cos(angle);
        all[sides].sin[k] = std::sin(angle);
      }
    return all;
  }();
  return rings[n];
}

}  // namespace

ProbePose::ProbePose(const ProbeSpec& spec, const Vec3& entry, const Vec3& tip)
    : shape_(spec.shape), radius_(spec.radius), entry_(entry), tip_(tip) {
  const Vec3 along = tip - entry;
  length_ = along.norm();
  // A zero-length probe (tip at the trocar) keeps a fixed axis so the shape stays defined.
  axis_ = length_ > 0.0 ? Vec3(along / length_) : Vec3(0, 0, 1);
  // The cap frame of docs/model.md item 2: the world axis least aligned with
  // the probe, first of x, y, z on a tie, so every caller gets the same vertices.
  int w = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(axis_[k]) < std::abs(axis_[w])) w = k;
  const Vec3 world = Vec3::Unit(w);
  u_ = (world - world.dot(axis_) * axis_).normalized();
  v_ = axis_.cross(u_);

  bounds_ = Box::empty();
  switch (shape_) {
    case ProbeShape::prism: {
      const int n = spec.sides;
      const Ring& unit = ring(n);
      vertex_count_ = 2 * n;
      for (int k = 0; k < n; ++k) {
        const Vec3 offset = radius_ * (unit.cos[k] * u_ + unit.sin[k] * v_);
        vertices_[k] = entry_ + offset;
        vertices_[n + k] = tip_ + offset;
      }
      for (int i = 0; i < vertex_count_; ++i) bounds_.extend(vertices_[i]);
      break;
    }
    case ProbeShape::cylinder: {
      // A disc of radius r with unit normal a spans r*sqrt(1 - a_k^2) along axis k.
      const Vec3 half = radius_ * (Vec3::Ones() - axis_.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      bounds_.extend(entry_ - half), bounds_.extend(entry_ + half);
      bounds_.extend(tip_ - half), bounds_.extend(tip_ + half);
      break;
    }
    case ProbeShape::capsule:
      bounds_.extend(entry_), bounds_.extend(tip_);
      bounds_ = bounds_.grown(radius_);
      break;
  }
}

Vec3 ProbePose::segment_support(const Vec3& d) const { return d.dot(axis_) >= 0.0 ? tip_ : entry_; }

double ProbePose::axis_distance(const Vec3& p) const {
  const Vec3 from_entry = p - entry_;
  const double t = std::clamp(from_entry.dot(axis_), 0.0, length_);
  return (from_entry - t * axis_).norm();
}

Vec3 ProbePose::support(const Vec3& d) const {
  switch (shape_) {
    case ProbeShape::prism: {
      int best = 0;
      double best_value = d.dot(vertices_[0]);
      for (int i = 1; i < vertex_count_; ++i) {
        const double value = d.dot(vertices_[i]);
        if (value > best_value) best_value = value, best = i;
      }
      return vertices_[best];
    }
    case ProbeShape::cylinder: {
      const Vec3 cap = segment_support(d);
      // For d (nearly) along the axis every point of the cap ties, and the
      // radial part is rounding noise whose direction need not be
      // perpendicular to the axis: take the cap's centre then. The support
      // value is off by at most radius * 1e-9 * |d|.
      const Vec3 radial = d - d.dot(axis_) * axis_;
      const double n = radial.norm();
      return n > 1e-9 * d.norm() ? Vec3(cap + radius_ / n * radial) : cap;
    }
    case ProbeShape::capsule: {
      const double n = d.norm();
      return n > 1e-300 ? Vec3(segment_support(d) + radius_ / n * d) : segment_support(d);
    }
  }
  return tip_;
}

}  // namespace mirsplan

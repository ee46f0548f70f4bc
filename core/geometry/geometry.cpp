#include <limits>

#include <mirsplan/geometry.h>

namespace mirsplan {

Box Box::empty() {
  const double inf = std::numeric_limits<double>::infinity();
  return Box{Vec3::Constant(inf), Vec3::Constant(-inf)};
}

void Box::extend(const Vec3& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Box::extend(const Box& b) {
  min = min.cwiseMin(b.min);
  max = max.cwiseMax(b.max);
}

Box Box::grown(double margin) const {
  return Box{min - Vec3::Constant(margin), max + Vec3::Constant(margin)};
}

bool Box::contains(const Vec3& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

bool Box::overlaps(const Box& b) const {
  return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
}

}  // namespace mirsplan

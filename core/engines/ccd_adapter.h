// Glue between libccd's C callbacks and our types: vector conversion and the
// probe's support and centre, for the core's libccd engines. (The plain
// baseline of `mirsplan bench pd`, outside the core, has its own copy.)
#pragma once

#include <ccd/ccd.h>

#include <mirsplan/geometry.h>
#include <mirsplan/probe.h>

namespace mirsplan::ccd_adapter {

inline Vec3 to_vec(const ccd_vec3_t* v) { return Vec3(v->v[0], v->v[1], v->v[2]); }

inline void to_ccd(const Vec3& p, ccd_vec3_t* v) {
  v->v[0] = p.x();
  v->v[1] = p.y();
  v->v[2] = p.z();
}

// libccd hands each callback the object pointer it was given: here a ProbePose.
inline void probe_support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  to_ccd(static_cast<const ProbePose*>(object)->support(to_vec(dir)), out);
}

inline void probe_center(const void* object, ccd_vec3_t* out) {
  to_ccd(static_cast<const ProbePose*>(object)->center(), out);
}

}  // namespace mirsplan::ccd_adapter

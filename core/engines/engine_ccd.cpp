// The libccd 2.1 baselines: "ccd-epa" (ccdGJKPenetration, libccd's GJK + EPA,
// what the paper used) and "ccd-mpr" (ccdMPRPenetration, Minkowski portal
// refinement). Neither is exact: libccd's EPA can close its polytope wrongly
// and stop short of D's nearest face, and MPR measures the depth along the
// ray from D's interior point through the origin, not the minimum one.
#include <ccd/ccd.h>

#include "engines/ccd_adapter.h"
#include "engines/engines.h"
#include "narrow_phase/minkowski.h"

namespace mirsplan {
namespace {

// Bounded: with CCD_INIT's default (no limit) libccd's EPA did not return on
// some poses of tests/core/engines/test_penetration_accuracy.cpp.
constexpr unsigned long kMaxIterations = 500;
// libccd's default is 1e-4; on the accuracy test's 3000-point sphere that
// leaves 35 of 60 depths off by more than 1e-3 mm, against 12 with 1e-6.
constexpr double kEpaTolerance = 1e-6;   // mm
constexpr double kMprTolerance = 1e-6;   // mm
constexpr double kDistTolerance = 1e-8;  // mm

using ccd_adapter::probe_center;
using ccd_adapter::probe_support;
using ccd_adapter::to_ccd;
using ccd_adapter::to_vec;

struct PartObject {
  HullSupport support;
  Vec3 center;
};

void part_support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  to_ccd(static_cast<const PartObject*>(object)->support(to_vec(dir)), out);
}

void part_center(const void* object, ccd_vec3_t* out) {
  to_ccd(static_cast<const PartObject*>(object)->center, out);
}

ccd_t make_ccd() {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = probe_support;
  ccd.support2 = part_support;
  ccd.center1 = probe_center;
  ccd.center2 = part_center;
  ccd.max_iterations = kMaxIterations;
  ccd.epa_tolerance = kEpaTolerance;
  ccd.mpr_tolerance = kMprTolerance;
  ccd.dist_tolerance = kDistTolerance;
  return ccd;
}

using CcdPenetration = int (*)(const void*, const void*, const ccd_t*, ccd_real_t*, ccd_vec3_t*,
                               ccd_vec3_t*);

PenetrationResult ccd_depth(CcdPenetration penetration, const ProbePose& probe, const Part& part) {
  if (!may_overlap(probe, part)) return {};
  static const ccd_t ccd = make_ccd();
  const PartObject part_object{HullSupport(part.hull), part.center};
  ccd_real_t depth = 0.0;
  ccd_vec3_t dir, pos;
  to_ccd(Vec3::Zero(), &dir);
  to_ccd(Vec3::Zero(), &pos);
  PenetrationResult result;
  if (penetration(&probe, &part_object, &ccd, &depth, &dir, &pos) != 0) return result;
  result.intersecting = true;
  result.depth = depth > 0.0 ? depth : 0.0;
  // libccd: translating obj2 (the part) by depth along dir separates the two,
  // so the probe (obj1) moves the opposite way. dir is zero on touching contact.
  const Vec3 d = to_vec(&dir);
  const double n = d.norm();
  result.normal = n > 0.0 ? Vec3(-d / n) : Vec3::Zero();
  return result;
}

class CcdEpaEngine final : public PenetrationEngine {
 public:
  const char* name() const override { return "ccd-epa"; }
  bool exact() const override { return false; }
  PenetrationResult penetration_depth(const ProbePose& probe, const Part& part) const override {
    return ccd_depth(ccdGJKPenetration, probe, part);
  }
};

class CcdMprEngine final : public PenetrationEngine {
 public:
  const char* name() const override { return "ccd-mpr"; }
  bool exact() const override { return false; }
  PenetrationResult penetration_depth(const ProbePose& probe, const Part& part) const override {
    return ccd_depth(ccdMPRPenetration, probe, part);
  }
};

}  // namespace

std::unique_ptr<PenetrationEngine> make_ccd_epa_engine() {
  return std::make_unique<CcdEpaEngine>();
}
std::unique_ptr<PenetrationEngine> make_ccd_mpr_engine() {
  return std::make_unique<CcdMprEngine>();
}

}  // namespace mirsplan

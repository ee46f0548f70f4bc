// The engines behind make_engine(), one file each.
#pragma once

#include <memory>

#include <mirsplan/penetration.h>

namespace mirsplan {

std::unique_ptr<PenetrationEngine> make_exact_engine();      // engine_exact.cpp
std::unique_ptr<PenetrationEngine> make_ccd_epa_engine();    // engine_ccd.cpp
std::unique_ptr<PenetrationEngine> make_ccd_mpr_engine();    // engine_ccd.cpp
std::unique_ptr<PenetrationEngine> make_reference_engine();  // engine_reference.cpp

// Cheap rejection shared by the engines: the probe's box against the part's
// box, then the probe's axis segment against the part's bounding sphere.
// With a margin, whether they may come closer than it.
bool may_overlap(const ProbePose& probe, const Part& part, double margin = 0.0);

}  // namespace mirsplan

// The penetration engine a plan asks for, checked: plan(), evaluate() and
// search_ports() refuse an unknown engine, or one that does not support the
// probe's shape, with the same message.
#pragma once

#include <memory>
#include <string>

#include <mirsplan/penetration.h>
#include <mirsplan/probe.h>

namespace mirsplan {

// Throws std::invalid_argument naming the engine (and the shape).
std::unique_ptr<PenetrationEngine> engine_for(const std::string& name, ProbeShape shape);

}  // namespace mirsplan

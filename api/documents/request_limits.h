// Bounds on the numbers a request may carry: beyond them a request is a
// mistake (or an attempt to tie up a worker), not a plan anyone wants.
#pragma once

#include <cstddef>

namespace mirsplan::api {

constexpr int kMinSteps = 2;  // both ends of the path (model item 6)
constexpr int kMaxSteps = 10000;
constexpr long kMaxEvaluations = 10000000;
constexpr int kMaxRestarts = 1000;
constexpr int kMinSides = 3;
constexpr double kMaxProbeRadius = 100.0;  // mm; no laparoscopic instrument is wider
constexpr std::size_t kMaxTips = 100000;   // explicit tips in one evaluate request

// Port search: a plan per candidate, so candidates are bounded like work.
constexpr std::size_t kMaxPortCandidates = 10000;
constexpr long long kMaxPortsReturned = 100;
constexpr std::size_t kMaxSurfaceVertices = 2000000;
constexpr std::size_t kMaxSurfaceTriangles = 4000000;
constexpr double kDefaultPortSpacing = 10.0;  // mm
constexpr double kMinPortSpacing = 1.0;       // mm: finer than a trocar's own size

}  // namespace mirsplan::api

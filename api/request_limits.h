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

}  // namespace mirsplan::api

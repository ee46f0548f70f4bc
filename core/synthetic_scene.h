// A deterministic synthetic abdomen for examples, tests and benchmarks
// (`mirsplan scene-gen`): organs as point clouds on convex lobes, packed so
// that the straight path from start to goal crosses several of them.
#pragma once

#include <cstdint>

#include "core/planner.h"
#include "core/scene.h"

namespace mirsplan {

struct SyntheticAbdomenOptions {
  std::uint64_t seed = 1;
  int organs = 10;     // >= 2
  int points = 3000;   // surface points per organ, >= 50
};

struct SyntheticAbdomen {
  SceneSpec scene;
  PlanRequest request;  // entry_point, start, goal, degree, steps, bounding_box, probe
};

SyntheticAbdomen make_synthetic_abdomen(const SyntheticAbdomenOptions& options);

}  // namespace mirsplan

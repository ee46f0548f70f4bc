// A deterministic synthetic abdomen for examples, tests and benchmarks
// (`mirsplan scene-gen`): organs as point clouds on convex lobes, packed so
// that the straight path from start to goal crosses several of them.
#pragma once

#include <cstdint>

#include <mirsplan/planner.h>
#include <mirsplan/scene.h>

namespace mirsplan {

// Points per organ that the generator accepts (the bench scales up to 300,000).
constexpr int kMinOrganPoints = 50;
constexpr int kMaxOrganPoints = 1000000;

struct SyntheticAbdomenOptions {
  std::uint64_t seed = 1;
  int organs = 10;    // >= 2
  int points = 3000;  // surface points per organ, kMinOrganPoints..kMaxOrganPoints
  // Small soft bowel loops packed around the straight way from the port to
  // the target (0..kMaxClutter): a cluttered abdomen with many basins.
  int clutter = 0;
};

constexpr int kMaxClutter = 200;

struct SyntheticAbdomen {
  SceneSpec scene;
  PlanRequest request;  // entry_point, start, goal, degree, steps, bounding_box, probe
};

SyntheticAbdomen make_synthetic_abdomen(const SyntheticAbdomenOptions& options);

}  // namespace mirsplan

// The penetration-depth benchmark's fixed workload and its plain-libccd
// baseline, shared by `mirsplan bench pd` and tests/bench/pd_benchmark.cpp.
//
// The baseline is what a first user of libccd writes: ccdGJKPenetration
// (libccd's GJK + EPA) with a brute-force support over the RAW points of each
// part (no hull), every pose against every part (no culling), nothing kept
// from one query to the next (no warm start). Only the iteration count is
// bounded (libccd's default is unbounded, and its EPA did not return on some
// poses); the tolerances are libccd's defaults.
#pragma once

#include <cstdint>
#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/planner.h>
#include <mirsplan/probe.h>
#include <mirsplan/scene.h>

namespace mirsplan::bench {

constexpr int kTrajectoryDegree = 5;
constexpr int kTrajectorySteps = 150;
constexpr std::uint64_t kTrajectorySeed = 1;
constexpr unsigned long kBaselineMaxIterations = 500;

// The tips (kTrajectorySteps each) of `count` fixed random Bézier curves of
// degree kTrajectoryDegree: P_0 = request.start, P_d = request.goal, interior
// control points uniform in request.bounding_box, drawn from Random(seed).
std::vector<std::vector<Vec3>> random_trajectories(const PlanRequest& request, int count,
                                                   std::uint64_t seed = kTrajectorySeed);

class PlainCcdBaseline {
 public:
  // Keeps a copy of every part's raw points (not the hull's vertices).
  PlainCcdBaseline(const SceneSpec& spec, const ProbeSpec& probe, const Vec3& entry_point);

  // PD(T) = sum_o e_o max_part PD (paper eq. 3), every part queried.
  double pose_cost(const Vec3& tip) const;
  // G = sum over the tips (paper eq. 8).
  double trajectory_cost(const std::vector<Vec3>& tips) const;
  // ccdGJKPenetration of the probe against part `part` of object `object`; 0 when disjoint.
  double penetration_depth(const ProbePose& probe, int object, int part) const;

 private:
  struct RawPart {
    std::vector<Vec3> points;
    Vec3 center;  // mean of the points (libccd's MPR would use it; GJK+EPA does not)
  };
  struct RawObject {
    double stiffness;
    std::vector<RawPart> parts;
  };
  double depth(const ProbePose& probe, const RawPart& part) const;

  std::vector<RawObject> objects_;
  ProbeSpec probe_;
  Vec3 entry_point_;
};

}  // namespace mirsplan::bench

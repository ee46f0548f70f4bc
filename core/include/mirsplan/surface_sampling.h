// Candidate trocar positions on a triangle surface (the skin, the abdominal
// wall): points spread evenly over it, each with the surface's outward normal.
#pragma once

#include <optional>
#include <vector>

#include <mirsplan/geometry.h>
#include <mirsplan/mesh.h>

namespace mirsplan {

struct SurfacePoint {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // unit, outward
};

// A sphere that limits the sampling (a region of the wall around a landmark).
struct SamplingRegion {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;  // mm
};

// One point per cube of `spacing` mm (a grid anchored at the origin) that the
// surface crosses: the surface point of that cube nearest the mean of the
// cube's part of the surface, with the area-weighted mean normal of that part.
// Outward is the triangles' counter-clockwise side; a closed mesh whose
// signed volume is negative is taken as wound the other way. Degenerate
// triangles are skipped. With a region, only points within its radius are
// kept. Ordered by cube (x, then y, then z), so the same mesh gives the same
// points in the same order. Throws std::invalid_argument for spacing <= 0 or
// a triangle index out of range.
std::vector<SurfacePoint> sample_surface(const TriangleMesh& mesh, double spacing,
                                         const std::optional<SamplingRegion>& region = {});

}  // namespace mirsplan

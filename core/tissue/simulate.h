// The tissue check (docs/model.md, "Tissue"), after the paper's simulator
// test of each planned path (sections II-B and V): every organ part a
// mass-spring lattice (tissue/part_lattice.h), the probe moved through the
// path's poses in order, pivoting about the entry point, and the tissue
// relaxed to static equilibrium at each pose, warm-started from the one before.
// The probe holds the lattice nodes it reaches on its surface (they stick);
// the tissue's reaction on those nodes is the force on the probe.
// Private to the core's tissue target until the CLI and the service use it
// (issue 29): Bullet links only where it is built.
#pragma once

#include <vector>

#include <mirsplan/probe.h>
#include <mirsplan/scene.h>

namespace mirsplan {

struct TissueOptions {
  std::vector<double> youngs_modulus;  // Pa, one per scene object, each > 0
  double spacing = 2.0;                // mm between interior lattice nodes
  // Each part is held by its surface nodes on the side away from the entry
  // point: those within this share of the part's depth along the line from
  // the entry point to the part's centre, at its far end.
  double anchor_share = 0.1;
  double tolerance = 1e-6;  // N: a pose is relaxed once no free node feels more
  int max_steps = 200000;   // steps of one relaxation at most (a pose has up to 20 a part)
};

struct ObjectLoad {
  double max_displacement = 0;  // mm, the largest node displacement from rest
  double max_strain = 0;        // the largest relative spring elongation
  double energy = 0;            // mJ, elastic
  int contact_nodes = 0;        // nodes the probe holds
};

struct PoseLoad {
  Vec3 tip = Vec3::Zero();
  Vec3 force = Vec3::Zero();  // N, the tissue's push on the probe
  std::vector<ObjectLoad> by_object;
  int steps = 0;  // relaxation steps this pose took
  bool converged = true;
};

struct TissueResult {
  std::vector<PoseLoad> poses;
};

// Throws std::invalid_argument when the moduli are not one a scene object and
// > 0, the spacing is not > 0, or the anchor share is not in (0, 1).
TissueResult simulate_tissue(const Scene& scene, const ProbeSpec& probe, const Vec3& entry_point,
                             const std::vector<Vec3>& tips, const TissueOptions& options);

}  // namespace mirsplan

#include <cmath>

#include <gtest/gtest.h>

#include "tissue/simulate.h"

namespace mirsplan {
namespace {

// One organ: the block [-5, 5] x [-5, 5] x [0, 10] mm, probed from above.
Scene block_scene() {
  ObjectSpec block;
  block.name = "block";
  PartSpec part;
  for (int i = 0; i < 8; ++i)
    part.points.push_back(Vec3(i & 1 ? 5 : -5, i & 2 ? 5 : -5, i & 4 ? 10 : 0));
  block.parts.push_back(part);
  SceneSpec spec;
  spec.objects.push_back(block);
  return Scene::build(spec);
}

ProbeSpec cylinder() {
  ProbeSpec probe;
  probe.shape = ProbeShape::cylinder;
  probe.radius = 2.5;
  return probe;
}

TissueOptions options(double modulus = 5000) {
  TissueOptions o;
  o.youngs_modulus = {modulus};
  o.spacing = 1.0;
  o.tolerance = 1e-9;
  return o;
}

// The flat tip pressed d mm into the top face at (x, 0), straight down.
PoseLoad press(const Scene& scene, double d, double x = 0, double modulus = 5000) {
  const Vec3 entry(x, 0, 80);
  return simulate_tissue(scene, cylinder(), entry, {Vec3(x, 0, 10 - d)}, options(modulus))
      .poses.front();
}

TEST(Tissue, APressFaceOnMovesTheContactByItsDepth) {
  const Scene scene = block_scene();
  const PoseLoad load = press(scene, 0.3);
  ASSERT_TRUE(load.converged);
  const ObjectLoad& block = load.by_object[0];
  EXPECT_GT(block.contact_nodes, 0);
  EXPECT_NEAR(block.max_displacement, 0.3, 1e-9);  // the held nodes moved down by d
  EXPECT_GT(load.force.z(), 0);                    // the tissue pushes back up
  EXPECT_NEAR(load.force.x(), 0, 1e-3 * load.force.z());
  EXPECT_NEAR(load.force.y(), 0, 1e-3 * load.force.z());
  EXPECT_GT(block.energy, 0);
  EXPECT_GT(block.max_strain, 0);
}

TEST(Tissue, TheForceGrowsLinearlyWithDepthAndInProportionToTheModulus) {
  const Scene scene = block_scene();
  std::vector<double> depth, force;
  for (double d : {0.1, 0.2, 0.3, 0.4, 0.5}) {  // up to 5 % of the block's 10 mm
    depth.push_back(d);
    force.push_back(press(scene, d).force.z());
  }
  // R^2 of the least-squares line through the five.
  double md = 0, mf = 0;
  for (int i = 0; i < 5; ++i) md += depth[i] / 5, mf += force[i] / 5;
  double sdf = 0, sdd = 0, sff = 0;
  for (int i = 0; i < 5; ++i)
    sdf += (depth[i] - md) * (force[i] - mf), sdd += std::pow(depth[i] - md, 2),
        sff += std::pow(force[i] - mf, 2);
  EXPECT_GE(sdf * sdf / (sdd * sff), 0.99);
  // Twice the modulus, twice the force: the displacements are the same.
  EXPECT_NEAR(press(scene, 0.3, 0, 10000).force.z(), 2 * force[2], 1e-4 * force[2]);
}

// A flat probe wider than the block presses its whole top face down by d;
// its bottom is held (the anchors: surface nodes up to 1 mm from it). The
// lattice's springs give it the modulus E along its axes (docs/model.md), so
// the force lies between that of a free column, E A d / L, and of a column
// held from spreading sideways, (1 - v) / ((1 + v)(1 - 2 v)) E A d / L =
// 10/9 E A d / L (Poisson's ratio v = 0.2), over a length L of 9 to 10 mm.
TEST(Tissue, AWholeFacePressGivesTheLatticesModulus) {
  const Scene scene = block_scene();
  ProbeSpec wide = cylinder();
  wide.radius = 20;
  const double d = 0.05, modulus = 5000, area = 1e-4;  // 10 x 10 mm, in m^2
  const PoseLoad load =
      simulate_tissue(scene, wide, Vec3(0, 0, 80), {Vec3(0, 0, 10 - d)}, options(modulus)).poses[0];
  const double column = modulus * area * d / 10;  // N, over L = 10 mm
  EXPECT_GT(load.force.z(), column);
  EXPECT_LT(load.force.z(), 10.0 / 9.0 * column * 10 / 9);
}

TEST(Tissue, APathThatClearsTheOrganLoadsNothing) {
  const Scene scene = block_scene();
  const TissueResult r =
      simulate_tissue(scene, cylinder(), Vec3(0, 0, 80),
                      {Vec3(0, 0, 40), Vec3(4, 0, 15), Vec3(-2, 2, 10.5)}, options());
  for (const PoseLoad& pose : r.poses) {
    EXPECT_EQ(pose.force, Vec3::Zero());
    EXPECT_EQ(pose.by_object[0].max_displacement, 0.0);
    EXPECT_EQ(pose.by_object[0].energy, 0.0);
    EXPECT_EQ(pose.by_object[0].contact_nodes, 0);
  }
}

TEST(Tissue, MirroredPressesGiveMirroredLoads) {
  const Scene scene = block_scene();
  // The lattice has the block's mirror symmetry: x -> -x mirrors the loads
  // (to rounding: Bullet sums the springs' forces in its own order).
  const PoseLoad right = press(scene, 0.3, 2), left = press(scene, 0.3, -2);
  EXPECT_GT(right.force.x(), 1e-3 * right.force.z());  // pushed off-centre, leaning
  EXPECT_NEAR(right.force.z(), left.force.z(), 1e-6 * right.force.z());
  EXPECT_NEAR(right.force.x(), -left.force.x(), 1e-6 * right.force.z());
  EXPECT_NEAR(right.force.y(), left.force.y(), 1e-6 * right.force.z());
  EXPECT_NEAR(right.by_object[0].energy, left.by_object[0].energy,
              1e-6 * right.by_object[0].energy);
}

TEST(Tissue, TheSameInputGivesTheSameBits) {
  const Scene scene = block_scene();
  const std::vector<Vec3> tips = {Vec3(0, 0, 11), Vec3(0, 0, 9.8), Vec3(0.5, 0, 9.6)};
  const TissueResult a = simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, options());
  const TissueResult b = simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, options());
  ASSERT_EQ(a.poses.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.poses[i].force, b.poses[i].force);
    EXPECT_EQ(a.poses[i].by_object[0].energy, b.poses[i].by_object[0].energy);
    EXPECT_EQ(a.poses[i].steps, b.poses[i].steps);
  }
  EXPECT_GT(a.poses[2].force.z(), a.poses[1].force.z());  // deeper, more force
}

TEST(Tissue, BadOptionsAreRefused) {
  const Scene scene = block_scene();
  const std::vector<Vec3> tips = {Vec3(0, 0, 9)};
  TissueOptions o = options();
  o.youngs_modulus = {};
  EXPECT_THROW(simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, o), std::invalid_argument);
  o = options(-1);
  EXPECT_THROW(simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, o), std::invalid_argument);
  o = options();
  o.spacing = 0;
  EXPECT_THROW(simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, o), std::invalid_argument);
  o = options();
  o.anchor_share = 1;
  EXPECT_THROW(simulate_tissue(scene, cylinder(), Vec3(0, 0, 80), tips, o), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

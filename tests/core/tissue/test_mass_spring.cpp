#include <gtest/gtest.h>

#include "tissue/mass_spring.h"

namespace mirsplan {
namespace {

// Five nodes 1 mm apart along x, four springs of k = 100 N/m.
SpringNetwork chain() {
  SpringNetwork net;
  for (int i = 0; i < 5; ++i) net.nodes.push_back(Vec3(i * 1e-3, 0, 0));
  for (int i = 0; i < 4; ++i) net.springs.push_back({i, i + 1});
  net.stiffness = 100;
  return net;
}

TEST(MassSpring, AStretchedChainSharesTheStretchEvenly) {
  const SpringNetwork net = chain();
  MassSpringBody body(net);
  const double stretch = 1e-4;  // 0.1 mm over four springs
  body.hold(0, net.nodes[0]);
  body.hold(4, net.nodes[4] + Vec3(stretch, 0, 0));
  RelaxOptions options;
  options.tolerance = 1e-10;
  const RelaxReport report = body.relax(options);
  ASSERT_TRUE(report.converged);
  EXPECT_LE(report.residual, 1e-10);
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR(body.position(i).x(), net.nodes[i].x() + i * stretch / 4, 1e-11) << i;
    EXPECT_EQ(body.position(i).y(), 0.0);
    EXPECT_FALSE(body.held(i));
  }
  // Each spring carries k * stretch / 4: the held ends feel it, inwards.
  EXPECT_NEAR(body.spring_force(4).x(), -100 * stretch / 4, 1e-9);
  EXPECT_NEAR(body.spring_force(0).x(), 100 * stretch / 4, 1e-9);
  EXPECT_NEAR(body.elastic_energy(), 4 * 0.5 * 100 * std::pow(stretch / 4, 2), 1e-15);
  EXPECT_NEAR(body.max_strain(), 0.025, 1e-8);
}

TEST(MassSpring, ABodyAtRestTakesNoStepAndStaysExactlyThere) {
  const SpringNetwork net = chain();
  MassSpringBody body(net);
  body.hold(0, net.nodes[0]);
  const RelaxReport report = body.relax(RelaxOptions{});
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.steps, 0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(body.position(i), net.nodes[i]);
  EXPECT_EQ(body.elastic_energy(), 0.0);
}

TEST(MassSpring, ReleasedNodesSpringBackAndTheSameInputGivesTheSameBits) {
  const SpringNetwork net = chain();
  std::vector<Vec3> first;
  for (int run = 0; run < 2; ++run) {
    MassSpringBody body(net);
    body.hold(0, net.nodes[0]);
    body.hold(4, net.nodes[4] + Vec3(0, 2e-4, 0));
    body.relax(RelaxOptions{});
    std::vector<Vec3> positions;
    for (int i = 0; i < 5; ++i) positions.push_back(body.position(i));
    if (run == 0)
      first = positions;
    else
      for (int i = 0; i < 5; ++i) EXPECT_EQ(positions[i], first[i]) << i;
    // Let the pulled end go: every spring returns to its rest length (the
    // chain, pinned at one end, may stay turned: springs resist only stretch).
    EXPECT_GT(body.max_strain(), 1e-3);
    body.release(4);
    RelaxOptions options;
    options.tolerance = 1e-12;
    ASSERT_TRUE(body.relax(options).converged);
    EXPECT_LT(body.max_strain(), 1e-9);
    EXPECT_LT(body.elastic_energy(), 1e-20);
  }
}

TEST(MassSpring, BadNetworksAreRefused) {
  SpringNetwork empty;
  EXPECT_THROW(MassSpringBody{empty}, std::invalid_argument);
  SpringNetwork net = chain();
  net.stiffness = 0;
  EXPECT_THROW(MassSpringBody{net}, std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

#include <gtest/gtest.h>

#include <mirsplan/bezier.h>
#include <mirsplan/random.h>

#include "tests/support/de_casteljau.h"

namespace mirsplan {
namespace {

using test::de_casteljau;

std::vector<Vec3> random_points(int n, std::uint64_t seed) {
  Random r(seed);
  std::vector<Vec3> p(n);
  for (auto& v : p) v = Vec3(r.uniform(-100, 100), r.uniform(-100, 100), r.uniform(-100, 100));
  return p;
}

TEST(Bezier, BernsteinFormMatchesDeCasteljauForEveryDegree) {
  for (int degree = kMinDegree; degree <= kMaxDegree; ++degree) {
    const auto points = random_points(degree + 1, 100 + degree);
    for (double u : {0.0, 0.1, 0.25, 0.5, 0.73, 0.999, 1.0})
      EXPECT_LT((bezier_point(points, u) - de_casteljau(points, u)).norm(), 1e-10)
          << "degree " << degree << " u " << u;
  }
}

TEST(Bezier, EndpointsAreTheFirstAndLastControlPoints) {
  const auto points = random_points(6, 7);
  EXPECT_EQ(bezier_point(points, 0.0), points.front());
  EXPECT_EQ(bezier_point(points, 1.0), points.back());
}

TEST(Bezier, BernsteinWeightsMatchTheBinomialFormula) {
  double w[6];
  bernstein_weights(5, 0.3, w);
  const double binomial[6] = {1, 5, 10, 10, 5, 1};
  double sum = 0;
  for (int i = 0; i <= 5; ++i) {
    EXPECT_NEAR(w[i], binomial[i] * std::pow(0.3, i) * std::pow(0.7, 5 - i), 1e-15);
    sum += w[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

TEST(Bezier, DegreeOneIsTheStraightSegment) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(10, 20, -30)};
  EXPECT_LT((bezier_point(points, 0.25) - Vec3(2.5, 5, -7.5)).norm(), 1e-14);
}

TEST(Bezier, SamplesIncludeBothEndsAndAreEvenlySpaced) {
  const auto u = sample_parameters(5);
  ASSERT_EQ(u.size(), 5u);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.25);
  EXPECT_EQ(u[2], 0.5);
  EXPECT_EQ(u[4], 1.0);
  EXPECT_EQ(sample_parameters(2), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(sample_parameters(150).size(), 150u);
}

TEST(Bezier, SamplerMatchesPointwiseEvaluation) {
  const auto points = random_points(8, 3);
  const BezierSampler sampler(7, 100);
  std::vector<Vec3> tips;
  sampler.sample(points, &tips);
  ASSERT_EQ(tips.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_DOUBLE_EQ(sampler.u(i), i / 99.0);
    EXPECT_LT((tips[i] - de_casteljau(points, i / 99.0)).norm(), 1e-10);
  }
  EXPECT_EQ(tips.front(), points.front());
  EXPECT_EQ(tips.back(), points.back());
}

}  // namespace
}  // namespace mirsplan

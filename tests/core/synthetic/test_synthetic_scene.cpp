// The synthetic abdomen: deterministic, valid for Scene::build, and laid out so
// that the straight path from start to goal crosses several organs.
#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <mirsplan/scene.h>
#include <mirsplan/synthetic_scene.h>

namespace mirsplan {
namespace {

SyntheticAbdomen make(std::uint64_t seed, int organs = 10, int points = 3000) {
  SyntheticAbdomenOptions options;
  options.seed = seed;
  options.organs = organs;
  options.points = points;
  return make_synthetic_abdomen(options);
}

bool inside_hull(const ConvexHull& hull, const Vec3& p) {
  for (const HullFacet& facet : hull.facets())
    if (facet.normal.dot(p) > facet.offset) return false;
  return true;
}

bool inside_object(const Object& object, const Vec3& p) {
  for (const Part& part : object.parts)
    if (inside_hull(part.hull, p)) return true;
  return false;
}

// Names of the objects whose hulls some of 200 points along start..goal lie in.
std::set<std::string> organs_on_straight_line(const Scene& scene, const PlanRequest& request) {
  std::set<std::string> names;
  for (int i = 0; i < 200; ++i) {
    const Vec3 p = request.start + (request.goal - request.start) * (i / 199.0);
    for (const Object& object : scene.objects())
      if (inside_object(object, p)) names.insert(object.name);
  }
  return names;
}

std::size_t point_count(const ObjectSpec& object) {
  std::size_t n = 0;
  for (const PartSpec& part : object.parts) n += part.points.size();
  return n;
}

void expect_same(const SyntheticAbdomen& a, const SyntheticAbdomen& b) {
  EXPECT_EQ(a.scene.name, b.scene.name);
  ASSERT_EQ(a.scene.objects.size(), b.scene.objects.size());
  for (std::size_t o = 0; o < a.scene.objects.size(); ++o) {
    const ObjectSpec& x = a.scene.objects[o];
    const ObjectSpec& y = b.scene.objects[o];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.stiffness, y.stiffness);
    EXPECT_EQ(x.max_penetration, y.max_penetration);
    ASSERT_EQ(x.parts.size(), y.parts.size());
    for (std::size_t p = 0; p < x.parts.size(); ++p) {
      ASSERT_EQ(x.parts[p].points.size(), y.parts[p].points.size());
      for (std::size_t i = 0; i < x.parts[p].points.size(); ++i)
        ASSERT_EQ(x.parts[p].points[i], y.parts[p].points[i])
            << x.name << " part " << p << " point " << i;
    }
  }
  EXPECT_EQ(a.request.entry_point, b.request.entry_point);
  EXPECT_EQ(a.request.start, b.request.start);
  EXPECT_EQ(a.request.goal, b.request.goal);
  EXPECT_EQ(a.request.bounding_box.min, b.request.bounding_box.min);
  EXPECT_EQ(a.request.bounding_box.max, b.request.bounding_box.max);
}

TEST(SyntheticAbdomen, SameSeedGivesIdenticalSceneAndRequest) {
  expect_same(make(1), make(1));
  expect_same(make(7, 100, 100), make(7, 100, 100));
}

TEST(SyntheticAbdomen, DifferentSeedGivesDifferentScene) {
  const SyntheticAbdomen a = make(1), b = make(2);
  EXPECT_NE(a.scene.objects[0].parts[0].points[0], b.scene.objects[0].parts[0].points[0]);
  EXPECT_NE(a.request.goal, b.request.goal);
}

TEST(SyntheticAbdomen, HasKOrgansWithUniqueValidNamesAndAboutPPoints) {
  const std::regex valid("[A-Za-z0-9_.-]{1,64}");
  for (int organs : {2, 10, 37}) {
    for (int points : {100, 3000}) {
      const SyntheticAbdomen abdomen = make(3, organs, points);
      ASSERT_EQ(abdomen.scene.objects.size(), static_cast<std::size_t>(organs));
      std::set<std::string> names;
      for (const ObjectSpec& object : abdomen.scene.objects) {
        EXPECT_TRUE(std::regex_match(object.name, valid)) << object.name;
        names.insert(object.name);
        EXPECT_NEAR(static_cast<double>(point_count(object)), points, 0.05 * points) << object.name;
      }
      EXPECT_EQ(names.size(), static_cast<std::size_t>(organs));
    }
  }
}

TEST(SyntheticAbdomen, TenOrgansHaveAnatomicalNames) {
  const SyntheticAbdomen abdomen = make(1);
  std::set<std::string> names;
  for (const ObjectSpec& object : abdomen.scene.objects) names.insert(object.name);
  for (const char* name : {"liver", "gallbladder", "stomach", "spleen", "pancreas", "kidney_left",
                           "kidney_right", "small_intestine", "large_intestine", "aorta"})
    EXPECT_EQ(names.count(name), 1u) << name;
  EXPECT_EQ(make(1, 12, 100).scene.objects.back().name, "organ_12");
}

TEST(SyntheticAbdomen, SeveralOrgansAreMadeOfSeveralParts) {
  for (int organs : {10, 100}) {
    const SyntheticAbdomen abdomen = make(1, organs, 300);
    const auto multi = std::count_if(abdomen.scene.objects.begin(), abdomen.scene.objects.end(),
                                     [](const ObjectSpec& o) { return o.parts.size() >= 2; });
    EXPECT_GE(multi, 3);
    EXPECT_GE(multi, organs / 4);
  }
}

TEST(SyntheticAbdomen, ExactlyOneObjectMustBeAvoidedAndStiffnessVaries) {
  for (int organs : {2, 10, 100}) {
    const SyntheticAbdomen abdomen = make(1, organs, 100);
    int avoided = 0;
    std::set<double> stiffness;
    for (const ObjectSpec& object : abdomen.scene.objects) {
      if (object.max_penetration && *object.max_penetration == 0.0) ++avoided;
      stiffness.insert(object.stiffness);
      EXPECT_GT(object.stiffness, 0.0);
    }
    EXPECT_EQ(avoided, 1) << organs;
    EXPECT_GE(stiffness.size(), 2u) << organs;
  }
}

TEST(SyntheticAbdomen, RequestUsesPlanDefaultsAndFifteenMillimetreTrocar) {
  for (std::uint64_t seed : {1, 2, 3}) {
    for (int organs : {2, 3, 6, 10, 100}) {
      const PlanRequest r = make(seed, organs, 200).request;
      EXPECT_EQ(r.degree, 5);
      EXPECT_EQ(r.steps, 100);
      EXPECT_EQ(r.probe.shape, ProbeShape::prism);
      EXPECT_EQ(r.probe.sides, 10);
      EXPECT_EQ(r.probe.radius, 2.5);
      EXPECT_NEAR((r.start - r.entry_point).norm(), 15.0, 0.01);
      // start lies on the way from entry to goal
      const Vec3 along = (r.goal - r.entry_point).normalized();
      EXPECT_NEAR((r.start - r.entry_point).normalized().dot(along), 1.0, 1e-5);
      // the goal lies deep in the abdomen, well beyond the start
      EXPECT_GT((r.goal - r.entry_point).norm(), 80.0) << organs << " organs";
    }
  }
}

TEST(SyntheticAbdomen, EntryIsAboveEveryOrganOnTheAnteriorWall) {
  for (int organs : {10, 100}) {
    const SyntheticAbdomen abdomen = make(1, organs, 300);
    for (const ObjectSpec& object : abdomen.scene.objects)
      for (const PartSpec& part : object.parts)
        for (const Vec3& p : part.points) ASSERT_LT(p.z(), abdomen.request.entry_point.z());
  }
}

TEST(SyntheticAbdomen, StartAndGoalLieInTheBoxAndOutsideEveryHull) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    for (int organs : {2, 3, 6, 10, 100}) {
      const SyntheticAbdomen abdomen = make(seed, organs, organs == 100 ? 100 : 3000);
      const Scene scene = Scene::build(abdomen.scene);
      const PlanRequest& r = abdomen.request;
      EXPECT_TRUE(r.bounding_box.contains(r.start));
      EXPECT_TRUE(r.bounding_box.contains(r.goal));
      EXPECT_TRUE(r.bounding_box.contains(scene.bounds().min));
      EXPECT_TRUE(r.bounding_box.contains(scene.bounds().max));
      for (const Object& object : scene.objects()) {
        EXPECT_FALSE(inside_object(object, r.start))
            << "seed " << seed << " start in " << object.name;
        EXPECT_FALSE(inside_object(object, r.goal))
            << "seed " << seed << " goal in " << object.name;
      }
    }
  }
}

TEST(SyntheticAbdomen, GoalIsJustOutsideTheLeftKidney) {
  const SyntheticAbdomen abdomen = make(1);
  const Scene scene = Scene::build(abdomen.scene);
  const auto kidney = std::find_if(scene.objects().begin(), scene.objects().end(),
                                   [](const Object& o) { return o.name == "kidney_left"; });
  ASSERT_NE(kidney, scene.objects().end());
  // distance from the goal to the kidney's hull, by its facet planes
  double outside = -1e300;
  for (const HullFacet& facet : kidney->parts.front().hull.facets())
    outside = std::max(outside, facet.normal.dot(abdomen.request.goal) - facet.offset);
  EXPECT_GT(outside, 2.0);
  EXPECT_LT(outside, 6.0);
}

TEST(SyntheticAbdomen, StraightLineCrossesSeveralOrgansButNotTheVessel) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    for (int organs : {10, 100}) {
      const SyntheticAbdomen abdomen = make(seed, organs, organs == 10 ? 3000 : 300);
      const Scene scene = Scene::build(abdomen.scene);
      const std::set<std::string> crossed = organs_on_straight_line(scene, abdomen.request);
      EXPECT_GE(crossed.size(), 2u) << "seed " << seed << ", " << organs << " organs";
      EXPECT_EQ(crossed.count("aorta"), 0u) << "seed " << seed;
    }
  }
}

TEST(SyntheticAbdomen, SceneBuildsForSmallAndLargeCounts) {
  for (int organs : {2, 10, 100}) {
    for (int points : {100, 3000}) {
      const SyntheticAbdomen abdomen = make(11, organs, points);
      Scene scene;
      ASSERT_NO_THROW(scene = Scene::build(abdomen.scene))
          << organs << " organs, " << points << " points";
      EXPECT_EQ(scene.objects().size(), static_cast<std::size_t>(organs));
    }
  }
  ASSERT_NO_THROW(Scene::build(make(11, 1000, 50).scene));
}

TEST(SyntheticAbdomen, TenOrgansFillARealisticAbdomen) {
  const Scene scene = Scene::build(make(1).scene);
  const Vec3 extent = scene.bounds().extent();
  EXPECT_GT(extent.x(), 240);
  EXPECT_LT(extent.x(), 360);
  EXPECT_GT(extent.y(), 280);
  EXPECT_LT(extent.y(), 420);
  EXPECT_GT(extent.z(), 150);
  EXPECT_LT(extent.z(), 250);
}

TEST(SyntheticAbdomen, ManyOrgansSpreadAtConstantDensity) {
  // The box grows with K instead of piling organs onto each other.
  const auto volume = [](int organs) {
    const Vec3 e = Scene::build(make(1, organs, 50).scene).bounds().extent();
    return e.x() * e.y() * e.z();
  };
  const double v10 = volume(10), v100 = volume(100), v1000 = volume(1000);
  EXPECT_GT(v100 / v10, 3.0);
  EXPECT_LT(v100 / v10, 30.0);
  EXPECT_GT(v1000 / v100, 4.0);
  EXPECT_LT(v1000 / v100, 30.0);
}

TEST(SyntheticAbdomen, NamedOrgansAndRequestDoNotDependOnK) {
  const SyntheticAbdomen a = make(5, 10, 200), b = make(5, 100, 200);
  for (std::size_t o = 0; o < 10; ++o)
    EXPECT_EQ(a.scene.objects[o].parts[0].points, b.scene.objects[o].parts[0].points);
  EXPECT_EQ(a.request.entry_point, b.request.entry_point);
  EXPECT_EQ(a.request.goal, b.request.goal);
}

TEST(SyntheticAbdomen, CoordinatesAreRoundedToHundredthsOfAMillimetre) {
  const SyntheticAbdomen abdomen = make(1, 10, 200);
  for (const ObjectSpec& object : abdomen.scene.objects)
    for (const PartSpec& part : object.parts)
      for (const Vec3& p : part.points)
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[k] * 100.0, std::round(p[k] * 100.0), 1e-6);
}

// The bench's largest scaling row: 300,000 points per organ, all kept.
TEST(SyntheticAbdomen, BuildsThreeHundredThousandPointsPerOrgan) {
  const SyntheticAbdomen abdomen = make(5, 2, 300000);
  for (const ObjectSpec& o : abdomen.scene.objects) {
    std::size_t n = 0;
    for (const PartSpec& part : o.parts) n += part.points.size();
    EXPECT_EQ(n, 300000u) << o.name;
  }
  ASSERT_NO_THROW(Scene::build(abdomen.scene));
}

TEST(SyntheticAbdomen, RejectsOutOfRangeOptions) {
  EXPECT_THROW(make(1, 1, 3000), std::invalid_argument);
  EXPECT_THROW(make(1, 1001, 3000), std::invalid_argument);
  EXPECT_THROW(make(1, 10, 49), std::invalid_argument);
  EXPECT_THROW(make(1, 10, 1000001), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan

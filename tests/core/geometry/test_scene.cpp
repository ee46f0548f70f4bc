#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <mirsplan/random.h>
#include <mirsplan/scene.h>

namespace mirsplan {
namespace {

std::vector<Vec3> cube(double size, const Vec3& at = Vec3::Zero()) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.push_back(at + size * Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  return p;
}

SceneSpec one_object(std::vector<PartSpec> parts) {
  SceneSpec spec;
  spec.objects.push_back(ObjectSpec{"liver", 2.0, std::nullopt, std::move(parts)});
  return spec;
}

// The SceneError thrown for `spec`, or a failure.
SceneError error_of(const SceneSpec& spec) {
  try {
    Scene::build(spec);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no SceneError";
  return SceneError(-9, -9, "");
}

TEST(Scene, HullOfACubeHasItsCornersVolumeAndBounds) {
  std::vector<Vec3> points = cube(10);
  points.push_back(Vec3(5, 5, 5));  // inside: not a hull vertex
  const Scene scene = Scene::build(one_object({{points}}));
  const Part& part = scene.objects()[0].parts[0];
  EXPECT_EQ(part.hull.vertices().size(), 8u);
  EXPECT_NEAR(part.hull.volume(), 1000.0, 1e-9);
  EXPECT_EQ(part.bounds.min, Vec3(0, 0, 0));
  EXPECT_EQ(part.bounds.max, Vec3(10, 10, 10));
  EXPECT_NEAR(part.radius, std::sqrt(75.0), 1e-12);
  EXPECT_EQ(part.point_count, 9u);
  for (const HullFacet& f : part.hull.facets()) {
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    for (const Vec3& v : part.hull.vertices()) EXPECT_LE(f.normal.dot(v), f.offset + 1e-9);
  }
}

TEST(Scene, HillClimbingSupportMatchesABruteForceScan) {
  Random random(11);
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    points.push_back(Vec3(30, 10, 5).cwiseProduct(d.normalized()));
  }
  const Scene scene = Scene::build(one_object({{points}}));
  const ConvexHull& hull = scene.objects()[0].parts[0].hull;
  ASSERT_GT(hull.vertices().size(), 100u);
  for (int t = 0; t < 500; ++t) {
    const Vec3 d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : hull.vertices()) best = std::max(best, d.dot(v));
    EXPECT_EQ(d.dot(hull.vertices()[hull.support_index(d, t % 50)]), best);
  }
}

// Without a hint the climb starts from the direction cube map; directions on
// cube edges and corners (ties between components) and zero components included.
TEST(Scene, CubeMapStartedSupportMatchesABruteForceScan) {
  Random random(12);
  std::vector<Vec3> points;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    points.push_back(Vec3(40, 12, 7).cwiseProduct(d.normalized()));
  }
  const Scene scene = Scene::build(one_object({{points}}));
  const ConvexHull& hull = scene.objects()[0].parts[0].hull;
  ASSERT_GT(hull.vertices().size(), 5000u);
  std::vector<Vec3> directions;
  for (int t = 0; t < 500; ++t)
    directions.emplace_back(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) directions.emplace_back(x, y, z);
  for (const Vec3& d : directions) {
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : hull.vertices()) best = std::max(best, d.dot(v));
    EXPECT_EQ(d.dot(hull.vertices()[hull.support_index(d)]), best) << d.transpose();
    EXPECT_EQ(d.dot(hull.support(d)), best) << d.transpose();
    EXPECT_EQ(d.dot(hull.vertices()[hull.support_index(d, 12345)]), best) << d.transpose();
  }
}

TEST(Scene, DegenerateInputNamesTheObjectAndPart) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::vector<Vec3> points;
    const char* message;
  };
  const std::vector<Case> cases = {
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, "3 points, a part needs at least 4"},
      {{Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3), Vec3(5, 5, 5)}, "collinear"},
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0.3, 0.7, 0)}, "coplanar"},
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, nan)}, "point 3 is not finite"},
  };
  for (const Case& c : cases) {
    const SceneError e = error_of(one_object({{cube(10)}, {c.points}}));
    EXPECT_EQ(e.object_index(), 0);
    EXPECT_EQ(e.part_index(), 1);
    EXPECT_NE(e.detail().find(c.message), std::string::npos) << e.detail();
  }
}

TEST(Scene, ObjectErrorsHaveNoPart) {
  SceneSpec spec = one_object({{cube(10)}});
  spec.objects[0].stiffness = 0.0;
  EXPECT_EQ(error_of(spec).part_index(), -1);
  spec.objects[0].stiffness = 1.0;
  spec.objects[0].max_penetration = -1.0;
  EXPECT_NE(error_of(spec).detail().find("max_penetration"), std::string::npos);
  spec.objects[0].max_penetration.reset();
  spec.objects[0].parts.clear();
  EXPECT_NE(error_of(spec).detail().find("at least one part"), std::string::npos);
}

TEST(Scene, BoundsCoverEveryObject) {
  SceneSpec spec = one_object({{cube(10)}, {cube(5, Vec3(20, 0, 0))}});
  spec.objects.push_back(ObjectSpec{"kidney", 3.0, 0.0, {{cube(1, Vec3(-4, -4, -4))}}});
  const Scene scene = Scene::build(spec);
  EXPECT_EQ(scene.part_count(), 3u);
  EXPECT_EQ(scene.objects()[0].bounds.max, Vec3(25, 10, 10));
  EXPECT_EQ(scene.bounds().min, Vec3(-4, -4, -4));
  EXPECT_EQ(scene.bounds().max, Vec3(25, 10, 10));
  EXPECT_EQ(*scene.objects()[1].max_penetration, 0.0);
}

}  // namespace
}  // namespace mirsplan

// Scene::build with a TaskRunner: the same hulls, tables, broad phase and
// errors as the one-by-one build.
#include <gtest/gtest.h>

#include <mirsplan/scene.h>
#include <mirsplan/synthetic_scene.h>

#include "tests/support/point_clouds.h"
#include "tests/support/thread_runner.h"

namespace mirsplan {
namespace {

void expect_same_hull(const ConvexHull& a, const ConvexHull& b) {
  EXPECT_EQ(a.vertices(), b.vertices());
  ASSERT_EQ(a.facets().size(), b.facets().size());
  for (std::size_t f = 0; f < a.facets().size(); ++f) {
    EXPECT_EQ(a.facets()[f].normal, b.facets()[f].normal);
    EXPECT_EQ(a.facets()[f].offset, b.facets()[f].offset);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.facets()[f].vertices[k], b.facets()[f].vertices[k]);
  }
  EXPECT_EQ(a.neighbour_offsets(), b.neighbour_offsets());
  EXPECT_EQ(a.neighbours(), b.neighbours());
  EXPECT_EQ(a.volume(), b.volume());
}

TEST(SceneParallel, HullsAndBroadPhaseEqualTheSerialBuild) {
  SyntheticAbdomenOptions options;
  options.points = 4000;
  const SceneSpec spec = make_synthetic_abdomen(options).scene;
  const Scene serial = Scene::build(spec);
  const test::ThreadRunner runner(3);
  const Scene parallel = Scene::build(spec, &runner);
  ASSERT_EQ(parallel.objects().size(), serial.objects().size());
  for (std::size_t o = 0; o < serial.objects().size(); ++o) {
    const Object &a = serial.objects()[o], &b = parallel.objects()[o];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.bounds.min, b.bounds.min);
    EXPECT_EQ(a.bounds.max, b.bounds.max);
    ASSERT_EQ(a.parts.size(), b.parts.size());
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
      expect_same_hull(a.parts[p].hull, b.parts[p].hull);
      EXPECT_EQ(a.parts[p].radius, b.parts[p].radius);
      EXPECT_EQ(a.parts[p].point_count, b.parts[p].point_count);
      // The cube map is private; its answers are what a caller sees.
      for (const Vec3& d : test::fibonacci_sphere(200, 1.0, Vec3::Zero()))
        EXPECT_EQ(a.parts[p].hull.support_index(d), b.parts[p].hull.support_index(d));
    }
  }
  EXPECT_GT(serial.part_count(), 10u);
  Box query = Box::empty();
  query.extend(serial.bounds().center());
  query.extend(serial.bounds().center() + Vec3(40, 40, 40));
  std::vector<PartRef> a, b;
  serial.broad_phase().overlapping(query, &a);
  parallel.broad_phase().overlapping(query, &b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].object, b[i].object);
    EXPECT_EQ(a[i].part, b[i].part);
  }
}

// The error a one-by-one build meets first: an object's own fields before its
// parts, earlier objects before later ones, however the tasks were ordered.
TEST(SceneParallel, FirstErrorIsTheSerialBuildsFirst) {
  const std::vector<Vec3> good = test::fibonacci_sphere(500, 10.0, Vec3::Zero());
  const std::vector<Vec3> flat = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  const auto object = [](const std::string& name, double stiffness,
                         std::vector<std::vector<Vec3>> parts) {
    ObjectSpec o{name, stiffness, std::nullopt, {}};
    for (auto& p : parts) o.parts.push_back({std::move(p)});
    return o;
  };
  struct Case {
    SceneSpec spec;
    int object, part;
  };
  const std::vector<Case> cases = {
      {{"", {object("a", 1, {good, flat, flat}), object("b", 0, {good})}}, 0, 1},
      {{"", {object("a", 0, {good}), object("b", 1, {flat})}}, 0, -1},
      {{"", {object("a", 1, {good}), object("b", 1, {good, flat}), object("c", -1, {})}}, 1, 1},
      {{"", {object("a", 1, {good}), object("b", 1, {})}}, 1, -1},
  };
  const test::ThreadRunner runner(2);
  for (const Case& c : cases) {
    for (const TaskRunner* r :
         {static_cast<const TaskRunner*>(nullptr), static_cast<const TaskRunner*>(&runner)}) {
      try {
        Scene::build(c.spec, r);
        ADD_FAILURE() << "no SceneError";
      } catch (const SceneError& e) {
        EXPECT_EQ(e.object_index(), c.object);
        EXPECT_EQ(e.part_index(), c.part);
      }
    }
  }
}

}  // namespace
}  // namespace mirsplan

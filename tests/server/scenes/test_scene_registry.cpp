// The cache of built scenes: least recently used evicted past the limit,
// rebuilt from the store on demand into the same hulls, deletions honoured,
// and a scene bigger than the whole cache served but not kept.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

namespace mirsplan::server {
namespace {

// `n` points on a sphere (a spiral, all of them hull vertices) about `centre`.
SceneSpec sphere_scene(int n, double centre) {
  PartSpec part;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z), a = 2.399963 * i;
    part.points.emplace_back(centre + 10 * r * std::cos(a), 10 * r * std::sin(a), 10 * z);
  }
  ObjectSpec object;
  object.name = "liver";
  object.parts.push_back(part);
  SceneSpec spec;
  spec.name = "s";
  spec.objects.push_back(object);
  return spec;
}

class SceneRegistryTest : public ::testing::Test {
 protected:
  // Stores a scene and returns it built, as an upload does.
  std::shared_ptr<const Scene> upload(SceneRegistry& registry, const std::string& id,
                                      const SceneSpec& spec) {
    StoredScene record{id, 0, "{}", api::scene_text(spec)};
    store_->put_scene(record);
    auto scene = std::make_shared<const Scene>(Scene::build(spec));
    registry.add(id, scene);
    return scene;
  }

  std::unique_ptr<Store> store_ = open_sqlite_store(":memory:");
};

TEST(SceneMemory, CountsEveryHullArray) {
  const Scene scene = Scene::build(sphere_scene(500, 0));
  const ConvexHull& hull = scene.objects()[0].parts[0].hull;
  ASSERT_EQ(hull.vertices().size(), 500u);
  // At least the vertices, the facets (2V - 4 of them) and the adjacency.
  const std::size_t floor =
      500 * sizeof(Vec3) + 996 * sizeof(HullFacet) + (501 + hull.neighbours().size()) * sizeof(int);
  EXPECT_GE(hull.memory_bytes(), floor);
  EXPECT_GE(scene.memory_bytes(), hull.memory_bytes() + sizeof(Scene));
  // Twice the points, about twice the bytes.
  const double ratio =
      double(Scene::build(sphere_scene(1000, 0)).memory_bytes()) / double(scene.memory_bytes());
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.2);
}

TEST_F(SceneRegistryTest, EvictsTheLeastRecentlyUsedAndRebuildsTheSameHulls) {
  const std::size_t one = Scene::build(sphere_scene(400, 0)).memory_bytes();
  SceneRegistry registry(*store_, 2 * one + one / 2);  // room for two
  const auto a = upload(registry, "sc_a", sphere_scene(400, 0));
  upload(registry, "sc_b", sphere_scene(400, 100));
  EXPECT_EQ(registry.get("sc_a"), a);  // a hit; now b is the least recently used
  upload(registry, "sc_c", sphere_scene(400, 200));
  SceneCacheStats stats = registry.stats();
  EXPECT_EQ(stats.scenes, 2u);
  EXPECT_EQ(stats.evictions, 1u);
  EXPECT_EQ(stats.hits, 1u);
  EXPECT_EQ(stats.rebuilds, 0u);
  EXPECT_LE(stats.bytes, stats.limit_bytes);
  EXPECT_EQ(registry.get("sc_a"), a);  // a stayed; b went

  const auto b = registry.get("sc_b");  // rebuilt from the stored document
  ASSERT_NE(b, nullptr);
  stats = registry.stats();
  EXPECT_EQ(stats.rebuilds, 1u);
  EXPECT_EQ(stats.evictions, 2u);  // c was the least recently used
  const Scene original = Scene::build(sphere_scene(400, 100));
  const ConvexHull &rebuilt = b->objects()[0].parts[0].hull,
                   &expected = original.objects()[0].parts[0].hull;
  ASSERT_EQ(rebuilt.vertices().size(), expected.vertices().size());
  for (std::size_t i = 0; i < expected.vertices().size(); ++i)
    EXPECT_EQ(rebuilt.vertices()[i], expected.vertices()[i]) << i;
  EXPECT_EQ(rebuilt.neighbours(), expected.neighbours());
  EXPECT_EQ(registry.get("sc_b"), b);  // kept once rebuilt
}

TEST_F(SceneRegistryTest, DeletedScenesAreGoneAndOversizedOnesAreServedButNotKept) {
  SceneRegistry registry(*store_, 1 << 20);
  upload(registry, "sc_a", sphere_scene(100, 0));
  ASSERT_TRUE(store_->delete_scene("sc_a"));
  EXPECT_EQ(registry.get("sc_a"), nullptr);  // cached, but the store no longer has it
  EXPECT_EQ(registry.stats().scenes, 0u);
  EXPECT_EQ(registry.get("sc_never"), nullptr);

  SceneRegistry tiny(*store_, 1000);  // smaller than any scene
  upload(tiny, "sc_big", sphere_scene(100, 0));
  EXPECT_EQ(tiny.stats().scenes, 0u);
  EXPECT_EQ(tiny.stats().bytes, 0u);
  const auto served = tiny.get("sc_big");
  ASSERT_NE(served, nullptr);
  EXPECT_EQ(served->objects()[0].parts[0].hull.vertices().size(), 100u);
  EXPECT_EQ(tiny.stats().scenes, 0u);
}

TEST_F(SceneRegistryTest, ConcurrentRequestsForAnEvictedSceneShareOneRebuild) {
  const std::size_t one = Scene::build(sphere_scene(20000, 0)).memory_bytes();
  SceneRegistry registry(*store_, one + one / 2);  // room for one
  upload(registry, "sc_a", sphere_scene(20000, 0));
  upload(registry, "sc_b", sphere_scene(20000, 100));  // evicts a
  ASSERT_EQ(registry.stats().evictions, 1u);
  // Four requests for a at once: one rebuilds it (tens of milliseconds), the
  // others wait for that rebuild or find its result cached.
  std::atomic<bool> go{false};
  std::vector<std::shared_ptr<const Scene>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] {
      while (!go) std::this_thread::yield();
      got[i] = registry.get("sc_a");
    });
  go = true;
  for (std::thread& t : threads) t.join();
  ASSERT_NE(got[0], nullptr);
  for (const auto& scene : got) EXPECT_EQ(scene, got[0]);
  EXPECT_EQ(registry.stats().rebuilds, 1u);
  EXPECT_EQ(registry.stats().scenes, 1u);
}

}  // namespace
}  // namespace mirsplan::server

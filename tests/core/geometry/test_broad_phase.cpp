// The broad phase returns exactly the parts whose boxes overlap the query,
// as a brute-force pass over every box does.
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/broad_phase.h>
#include <mirsplan/random.h>
#include <mirsplan/scene.h>

namespace mirsplan {
namespace {

Box random_box(Random& random, double size) {
  const Vec3 c(random.uniform(-200, 200), random.uniform(-200, 200), random.uniform(-200, 200));
  const Vec3 h(random.uniform(0, size), random.uniform(0, size), random.uniform(0, size));
  return Box{c - h, c + h};
}

std::vector<std::pair<int, int>> pairs(const std::vector<PartRef>& refs) {
  std::vector<std::pair<int, int>> out;
  for (const PartRef& r : refs) out.emplace_back(r.object, r.part);
  return out;
}

TEST(BroadPhase, FindsExactlyTheOverlappingBoxes) {
  Random random(31);
  for (int n : {0, 1, 3, 4, 5, 17, 1000}) {
    std::vector<Box> boxes;
    std::vector<PartRef> refs;
    for (int i = 0; i < n; ++i)
      boxes.push_back(random_box(random, 15)), refs.push_back({i / 3, i % 3});
    const BroadPhase bp(boxes, refs);
    EXPECT_EQ(bp.size(), static_cast<std::size_t>(n));
    int found = 0;
    for (int q = 0; q < 300; ++q) {
      Box query = random_box(random, q % 2 ? 60 : 5);
      if (q % 10 == 0 && n > 0) query = boxes[q % n];  // a box itself
      if (q % 10 == 1 && n > 0)
        query = Box{boxes[q % n].max, boxes[q % n].max + Vec3::Ones()};  // touching a corner
      std::vector<PartRef> expected;
      for (int i = 0; i < n; ++i)
        if (boxes[i].overlaps(query)) expected.push_back(refs[i]);
      std::vector<PartRef> got;
      bp.overlapping(query, &got);
      ASSERT_EQ(pairs(got), pairs(expected)) << "n " << n << " query " << q;
      found += static_cast<int>(got.size());
    }
    if (n == 1000) {
      EXPECT_GT(found, 300);
    }
  }
}

TEST(BroadPhase, SceneIndexesEveryPartByItsBounds) {
  SceneSpec spec;
  Random random(32);
  for (int o = 0; o < 30; ++o) {
    ObjectSpec object{"o" + std::to_string(o), 1.0, std::nullopt, {}};
    for (int p = 0; p < 1 + o % 3; ++p) {
      PartSpec part;
      const Vec3 c(random.uniform(-100, 100), random.uniform(-100, 100), random.uniform(-100, 100));
      for (int i = 0; i < 40; ++i)
        part.points.push_back(
            c + Vec3(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5)));
      object.parts.push_back(part);
    }
    spec.objects.push_back(object);
  }
  const Scene scene = Scene::build(spec);
  EXPECT_EQ(scene.broad_phase().size(), scene.part_count());
  for (int q = 0; q < 200; ++q) {
    const Box query = random_box(random, 30);
    std::vector<PartRef> expected;
    for (std::size_t o = 0; o < scene.objects().size(); ++o)
      for (std::size_t p = 0; p < scene.objects()[o].parts.size(); ++p)
        if (scene.objects()[o].parts[p].bounds.overlaps(query))
          expected.push_back({int(o), int(p)});
    std::vector<PartRef> got;
    scene.broad_phase().overlapping(query, &got);
    ASSERT_EQ(pairs(got), pairs(expected)) << "query " << q;
  }
}

}  // namespace
}  // namespace mirsplan

// A deterministic synthetic abdomen (synthetic_scene.h). Organs are unions of
// ellipsoidal lobes, each lobe one convex part sampled on its surface
// (lobe.h): the ten named organs of anatomy.h, and more generic ones
// (generic_organs.h) so that density stays constant as K grows. The request
// approaches the left kidney from the anterior wall through the bowel
// (approach.h); clutter.h packs bowel loops around its straight way.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <mirsplan/synthetic_scene.h>

#include "synthetic/anatomy.h"
#include "synthetic/approach.h"
#include "synthetic/clutter.h"
#include "synthetic/generic_organs.h"

namespace mirsplan {
namespace {

using namespace synthetic;

constexpr int kMinOrgans = 2;
constexpr int kMaxOrgans = 1000;
constexpr double kWallAboveOrgans = 16;  // mm: start (15 mm in) stays above every organ
constexpr double kAbdomenTop = 90;  // the named organs' anterior extent: the wall is never lower

}  // namespace

SyntheticAbdomen make_synthetic_abdomen(const SyntheticAbdomenOptions& options) {
  if (options.organs < kMinOrgans || options.organs > kMaxOrgans)
    throw std::invalid_argument("organs must be in [2, 1000]");
  if (options.points < kMinOrganPoints || options.points > kMaxOrganPoints)
    throw std::invalid_argument("points must be in [50, 1000000]");
  if (options.clutter < 0 || options.clutter > kMaxClutter)
    throw std::invalid_argument("clutter must be in [0, 200]");

  // One stream per organ slot: organ i is the same whatever K is.
  const int named = static_cast<int>(anatomy().size());
  Rng master(options.seed);
  std::vector<std::uint64_t> seeds(std::max(options.organs, named));
  for (auto& s : seeds) s = master();

  std::vector<Organ> organs;
  std::vector<Rng> streams;
  int target = -1;
  for (int i = 0; i < named; ++i) {
    if (anatomy()[i].keep_rank >= options.organs) continue;
    if (i == kTargetOrgan) target = static_cast<int>(organs.size());
    streams.emplace_back(seeds[i]);
    organs.push_back(make_anatomical_organ(anatomy()[i], streams.back()));
  }
  const double z_top = top_of(organs);
  const int generic = options.organs - static_cast<int>(organs.size());
  const std::vector<Cell> cells = generic_cells(generic);
  for (int s = 0; s < generic; ++s) {
    streams.emplace_back(seeds[named + s]);
    organs.push_back(make_generic_organ(named + s, cells[s], z_top, streams.back()));
  }

  SyntheticAbdomen result;
  result.scene.name = "synthetic-abdomen-s" + std::to_string(options.seed) + "-k" +
                      std::to_string(options.organs) + "-p" + std::to_string(options.points);
  if (options.clutter > 0) result.scene.name += "-c" + std::to_string(options.clutter);

  PlanRequest& request = result.request;
  // The wall stays put for every K (generic organs stay below z_top), and a
  // small subset (K < 10) still has the abdomen's depth.
  const double wall_z = round_cents(std::max(z_top, kAbdomenTop) + kWallAboveOrgans);
  const Approach approach = choose_approach(organs, target, wall_z, request.probe.radius);
  request.entry_point = approach.entry;
  request.goal = approach.goal;
  request.start =
      round_cents(approach.entry + kTrocarDepth * (approach.goal - approach.entry).normalized());

  // The loops come from a stream of their own, after the approach is chosen,
  // so the scene without clutter is unchanged and the port stays where it was.
  Rng clutter_rng(options.seed ^ 0x6A09E667F3BCC908ull);
  const int organs_without_clutter = static_cast<int>(organs.size());
  for (Organ& loop : pack_clutter(options.clutter, organs, request.start, request.goal, wall_z,
                                  request.probe.radius, clutter_rng)) {
    organs.push_back(std::move(loop));
    streams.emplace_back(clutter_rng());
  }
  Box bounds = Box::empty();
  for (std::size_t o = 0; o < organs.size(); ++o) {
    const bool loop = static_cast<int>(o) >= organs_without_clutter;
    const int points = loop ? std::max(kMinOrganPoints, options.points / 4) : options.points;
    result.scene.objects.push_back(to_object(organs[o], points, streams[o]));
    for (const PartSpec& part : result.scene.objects.back().parts)
      for (const Vec3& p : part.points) bounds.extend(p);
  }
  request.bounding_box = bounds.grown(kDefaultBoxMargin);
  request.bounding_box.extend(request.start);
  request.bounding_box.extend(request.goal);
  // Whole hundredths, like the points, so the written request reads cleanly.
  request.bounding_box.min = round_cents(request.bounding_box.min);
  request.bounding_box.max = round_cents(request.bounding_box.max);
  return result;
}

}  // namespace mirsplan

// Per-thread memory of the last separating direction found for each part:
// consecutive poses along a trajectory are close, so a direction that
// separated the probe from a part usually still does, and one support call
// proves it instead of a whole GJK run. The cache only decides how fast a
// disjoint pair is recognised, never what a query returns (a proof of
// separation gives PD = 0, as GJK would), so results do not depend on what a
// thread computed before. thread_local: CostFunction runs on many threads.
#pragma once

#include <cstdint>

#include <mirsplan/geometry.h>

namespace mirsplan {

class SeparationCache {
 public:
  // The remembered direction for `key`, or nullptr.
  const Vec3* find(const void* key) const {
    const Entry& e = entries_[slot(key)];
    return e.key == key ? &e.direction : nullptr;
  }
  void store(const void* key, const Vec3& direction) { entries_[slot(key)] = {key, direction}; }
  void forget(const void* key) {
    Entry& e = entries_[slot(key)];
    if (e.key == key) e.key = nullptr;
  }

 private:
  static constexpr std::size_t kSlots = 4096;  // direct-mapped; a collision only costs speed
  struct Entry {
    const void* key = nullptr;
    Vec3 direction = Vec3::Zero();
  };
  static std::size_t slot(const void* key) {
    const auto p = reinterpret_cast<std::uintptr_t>(key);
    return static_cast<std::size_t>((p >> 4) ^ (p >> 16)) & (kSlots - 1);
  }
  Entry entries_[kSlots];
};

}  // namespace mirsplan

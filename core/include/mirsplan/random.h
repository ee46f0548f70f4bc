// Seeded randomness that is the same on every standard library: the 64-bit
// Mersenne Twister is fully specified, the conversion to double is ours
// (std::uniform_real_distribution's is not).
#pragma once

#include <cstdint>
#include <random>

namespace mirsplan {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mirsplan

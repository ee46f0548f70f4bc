// The statistics the benchmarks report.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace mirsplan::cli {

// The median (the mean of the middle two for an even count); v non-empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The q-quantile by nearest rank: the ceil(q n)-th smallest value (q in (0, 1],
// v non-empty), so the 90th percentile of 40 seeds is the 36th best of them.
inline double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

// How far `value` lies above `best`, as a fraction of it (0 when both are 0).
inline double gap(double value, double best) {
  if (best > 0.0) return value / best - 1.0;
  return value > 0.0 ? INFINITY : 0.0;
}

}  // namespace mirsplan::cli

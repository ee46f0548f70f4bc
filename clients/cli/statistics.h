// The statistic the benchmarks report.
#pragma once

#include <algorithm>
#include <vector>

namespace mirsplan::cli {

// The median (the mean of the middle two for an even count); v non-empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace mirsplan::cli

#pragma once
// Order statistics for benchmark tables.
#include <algorithm>
#include <cmath>
#include <vector>

namespace stride {

/// The q-quantile (0..1) by linear interpolation between order statistics; 0 for an empty sample.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  double pos = q * (v.size() - 1);
  size_t i = static_cast<size_t>(std::floor(pos));
  size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - i) * (v[j] - v[i]);
}

}  // namespace stride

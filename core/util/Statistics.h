#pragma once
// Small robust statistics shared by the alignment, the change detection and the reports.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace sw {

// The upper median (element n/2 in order); 0 for an empty vector.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The q-quantile as element floor(q * n) in order (the last for q = 1); 0 for an empty vector.
template <typename T>
T percentile(std::vector<T> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The 95th percentile less the 5th: how far values reach without their few outliers (how far a
// frame's points reach along the shaft, say); 0 for an empty vector.
template <typename T>
T centralSpan(const std::vector<T>& v) {
  return percentile(v, 0.95) - percentile(v, 0.05);
}

}  // namespace sw

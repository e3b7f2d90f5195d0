#pragma once
// Small robust statistics shared by the alignment and the reports.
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

}  // namespace sw

#pragma once
// Small robust statistics shared by the alignment, the change detection and the reports.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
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

// centralSpan of the finite values among value(i), i < n, taken evenly from at most `samples`
// of them: how far a frame's points reach along one axis, without reading all of a large frame.
// nullopt when none is finite.
template <class Value>
std::optional<double> sampledCentralSpan(std::size_t n, Value&& value, std::size_t samples = 4000) {
  const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(samples, 1));
  std::vector<double> values;
  values.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) {
    const double v = value(i);
    if (std::isfinite(v)) values.push_back(v);
  }
  if (values.empty()) return std::nullopt;
  return centralSpan(values);
}

}  // namespace sw

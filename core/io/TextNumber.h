#pragma once
// Numbers in text formats (PLY ascii, PCD ascii, XYZ): std::from_chars, so no locale and no
// allocation. The whole token must be the number; a leading '+' is accepted, as some writers
// emit it.

#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace sw {

template <typename T>
bool parseNumber(std::string_view s, T& v) {
  if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

inline std::optional<double> parseDouble(std::string_view s) {
  double v = 0;
  if (!parseNumber(s, v)) return std::nullopt;
  return v;
}

}  // namespace sw

#pragma once
// Numbers as the scenario generators write them into YAML: the shortest text that reads back to
// the same double, and flow lists of them.

#include <charconv>
#include <string>
#include <vector>

namespace sextic::bench::detail {

inline std::string num(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

inline std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v[i]);
  return out + "]";
}

}  // namespace sextic::bench::detail

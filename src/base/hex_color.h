// "#rrggbb" or "#rrggbbaa", the one reading of a hex colour: the scene
// language's colours, the lecture style's palette and the DrawList's own.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace geofig::base {

// Straight sRGB components and alpha in [0, 1]; nullopt when `hex` is not
// '#' and six or eight hex digits.
inline std::optional<std::array<float, 4>> parse_hex_color(std::string_view hex) {
  if (hex.empty() || hex[0] != '#' || (hex.size() != 7 && hex.size() != 9)) return std::nullopt;
  const auto digit = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::array<float, 4> out{0, 0, 0, 1};
  for (size_t i = 1; i + 1 < hex.size(); i += 2) {
    const int hi = digit(hex[i]), lo = digit(hex[i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out[i / 2] = float(hi * 16 + lo) / 255.0f;
  }
  return out;
}

}  // namespace geofig::base

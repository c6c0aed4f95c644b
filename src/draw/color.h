// Colours of the DrawList: sRGB components in [0, 1] with straight alpha.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace geofig::draw {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Rgba&) const = default;
};

// "#rrggbb" or "#rrggbbaa"; nullopt when it is neither.
std::optional<Rgba> parse_hex_color(std::string_view hex);

inline constexpr Rgba kBlack{0, 0, 0, 1};
inline constexpr Rgba kWhite{1, 1, 1, 1};

}  // namespace geofig::draw

#include "draw/color.h"

#include "base/hex_color.h"

namespace geofig::draw {

std::optional<Rgba> parse_hex_color(std::string_view hex) {
  const auto c = base::parse_hex_color(hex);
  if (!c) return std::nullopt;
  return Rgba{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
}

}  // namespace geofig::draw

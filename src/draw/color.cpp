#include "draw/color.h"

namespace geofig::draw {

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::optional<Rgba> parse_hex_color(std::string_view hex) {
  if (hex.empty() || hex[0] != '#' || (hex.size() != 7 && hex.size() != 9)) return std::nullopt;
  float c[4] = {0, 0, 0, 1};
  for (size_t i = 0; i + 1 < hex.size(); i += 2) {
    const int hi = hex_digit(hex[i + 1]), lo = i + 2 < hex.size() ? hex_digit(hex[i + 2]) : -1;
    if (hi < 0 || lo < 0) return std::nullopt;
    c[i / 2] = float(hi * 16 + lo) / 255.0f;
  }
  return Rgba{c[0], c[1], c[2], c[3]};
}

}  // namespace geofig::draw

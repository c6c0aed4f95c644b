// Decoded images for comparison: 8-bit RGBA, rows top to bottom. Golden
// images are compared on these pixels, never on PNG bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace geofig::golden {

struct Pixels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Decodes a PNG file; nullopt (and `error` set) when it cannot.
std::optional<Pixels> read_png(const std::filesystem::path& path, std::string* error = nullptr);

// Writes a PNG (for reports; goldens come from the renderer's own writer).
bool write_png(const Pixels& p, const std::filesystem::path& path);

// A digest of the decoded pixels and the size: 64-bit FNV-1a, as 16 hex digits.
std::string digest(const Pixels& p);

}  // namespace geofig::golden

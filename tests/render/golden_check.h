// Compares a rendered image with tests/golden/NAME.png through geofig's
// golden tiers; a missing golden fails and writes the candidate to look at.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "golden/compare.h"
#include "golden/manifest.h"
#include "render/image.h"
#include "render/png.h"

namespace geofig::test {

inline golden::Pixels to_pixels(const render::Image& img) { return golden::Pixels{img.width, img.height, img.rgba}; }

inline void expect_matches_golden(const render::Image& img, double dpi, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(GEOFIG_SOURCE_DIR) / "tests" / "golden";
  const auto golden_png = dir / (name + ".png");
  const golden::Pixels actual = to_pixels(img);
  const std::filesystem::path out = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(out);
  const auto candidate = out / (name + ".png");
  std::string why;
  const auto expected = golden::read_png(golden_png, &why);
  if (!expected) {
    render::write_file_atomically(candidate, render::encode_png(img, dpi));
    FAIL() << "no golden " << golden_png << " (" << why << "); candidate written to " << candidate
           << " with digest " << golden::digest(actual) << ": look at it before accepting it";
  }
  const auto approved = golden::read_approved_digests(dir / (name + ".digests"));
  if (approved.count(golden::digest(actual))) return;  // exact tier
  const golden::Comparison c = golden::compare(actual, *expected);
  if (!c.passes(golden::Thresholds{}, long(actual.width) * actual.height)) {
    render::write_file_atomically(candidate, render::encode_png(img, dpi));
  }
  EXPECT_TRUE(c.passes(golden::Thresholds{}, long(actual.width) * actual.height))
      << name << ": " << c.real << " real, " << c.shift << " shifted, " << c.noise << " noise pixels; digest "
      << golden::digest(actual) << " not approved; candidate " << candidate;
}

}  // namespace geofig::test

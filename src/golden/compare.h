// Comparison of an actual image with its golden, in tiers (README, "Visual
// regression"): first an exact digest against the approved set, then,
// only when none matches, a tolerant comparison that classes every pixel as
// noise, shift or real.
#pragma once

#include <string>
#include <vector>

#include "golden/image.h"

namespace geofig::golden {

// The thresholds, in one place. A per-golden override must say why.
struct Thresholds {
  int noise_delta = 3;            // a channel differing by at most this is noise
  double max_shift_fraction = 0.005;  // of all pixels, at most this many may be "shift"
  long max_real_pixels = 0;       // pixels that differ beyond noise and shift
  long vector_max_real_pixels = 64;  // the same, for a PDF's or SVG's raster (vector_thresholds)
  // Of an object's pixels in a vector raster, at most this many real. More
  // than the PNG's 2 %: where the two back ends stack ink differently (a
  // hollow point's paper over a line, a small disc among translucent layers)
  // up to 7 % of a small disc differs; a part missing, or dashed another way,
  // is most of its pixels.
  double vector_object_real_fraction = 0.10;
};

// The tier a vector figure's raster is held to against the PNG golden: the
// same strokes, hidden runs, surfaces and labels, rasterized by another
// program (poppler's or librsvg's anti-aliasing, glyphs from outlines rather
// than FreeType's coverage, the surface image resampled): a channel may differ
// by more, and more pixels may be "shift". What is left as "real" is a part
// drawn or hidden differently. Derived from a golden's own thresholds.
Thresholds vector_thresholds(const Thresholds& png);

enum class PixelClass : uint8_t { same = 0, noise = 1, shift = 2, real = 3 };

struct Comparison {
  bool size_matches = true;
  long noise = 0, shift = 0, real = 0;
  std::vector<PixelClass> classes;  // per pixel, when the sizes match
  int width = 0;                     // of the images: classes' rows
  bool passes(const Thresholds& t, long total_pixels) const;
};

// Per pixel: equal; within noise_delta in every channel (noise); matching a
// pixel of the other image within one pixel's shift, within noise_delta, in
// both directions (shift); otherwise real.
Comparison compare(const Pixels& actual, const Pixels& expected, const Thresholds& t = {});

// The vector tier's comparison: compare(), and then a real pixel that lies on
// an anti-aliased edge of an object is taken for a shift. Another rasterizer
// puts an edge a fraction of a pixel elsewhere (a dash's end, a curve's side),
// and where the edge is sharp no neighbour is within noise_delta, so the shift
// test alone calls it real. A pixel is on an edge when the object map (either
// image's, id per pixel; an empty one is not used) has another id within one
// pixel, and it differs only as an edge does when each of its channels lies
// within the range of the expected image's 3x3 neighbourhood (widened by
// noise_delta): a blend of what is on either side of the edge. A part drawn
// in another colour, or stacked otherwise, falls outside that range.
Comparison compare_vector(const Pixels& actual, const Pixels& expected, const std::vector<uint32_t>& actual_ids,
                          const std::vector<uint32_t>& expected_ids, const Thresholds& t);

}  // namespace geofig::golden

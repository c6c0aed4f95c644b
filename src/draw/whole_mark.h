// A mark that reads as one thing — a right-angle square — is drawn in one
// style: hidden all over or seen all over, never dashed on one leg and solid
// on the other (docs/decisions.md, "A right-angle mark is one thing"). Both
// back ends decide it from the same samples of its path on screen: the raster
// ink shader (shaders/ink.frag, from the path its vertices carry) and the
// vector back end (vector/ink_pieces.cpp, through its depth oracle).
//
// The rule: the mark is in its hidden style when more than three eighths of
// its samples lie behind an opaque surface (asked as a stroke's centre line
// is: the lies-on bias of draw/look.h) — with `hidden_behind: all`, behind
// glass too; seen, its parts behind a surface are left out (something in
// front of it covers them) rather than drawn in the hidden style, and glass
// over a part of it tints that part, as it tints any stroke.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "draw/primitives.h"
#include "draw/screen_shapes.h"

namespace geofig::draw {

// How many samples of the path decide it, at the middles of equal lengths.
inline constexpr int kWholeMarkSamples = 16;

// A whole mark on screen: its two or three points, each in front of the eye.
struct WholeMarkPath {
  std::vector<ScreenPoint> points;
  // The samples, in order along the path.
  std::array<ScreenPoint, kWholeMarkSamples> samples() const;
};

// The path of `line` on screen when it is drawn as a whole (`whole`, two or
// three points, open, all in front of the eye); none otherwise, and then it
// is decided along its path as any stroke is.
std::optional<WholeMarkPath> whole_mark_path(const Polyline& line, const ViewTransform& view);

// Hidden from this many hidden samples on: more than three eighths of the
// mark. Seen, a mark's covered parts are left out, and a square that has lost
// close to half of itself (a whole leg behind a sphere) is no longer read as
// a square but as a tick; in its hidden style it keeps its shape.
inline constexpr int kWholeMarkHiddenFrom = kWholeMarkSamples * 3 / 8 + 1;
inline bool whole_mark_hidden(int hidden_samples) { return hidden_samples >= kWholeMarkHiddenFrom; }

}  // namespace geofig::draw

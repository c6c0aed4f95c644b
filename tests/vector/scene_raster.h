// A figure written in the scene language, and its pixels as the PNG and the
// rasterised PDF draw it, with and without one of its lines: for the tests
// that measure how ink is drawn in both back ends from scenes made for them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "draw/draw_list.h"
#include "golden/image.h"
#include "render/renderer.h"

namespace geofig::vector {

// `v` as the scene language writes a point: "[x, y, z]".
std::string yaml_point(const draw::Vec3& v);

// The DrawList of the scene `text` (a file of the scene language).
draw::DrawList scene_list(const std::string& text);

// One format's pixels of a figure with and without one of its lines.
struct Rendered {
  std::string format;  // "PNG" or "PDF"
  golden::Pixels with, bare;
};
// The PNG's and (where pdftocairo is installed) the PDF's, without the first
// panel's polyline `line` in `bare`.
std::vector<Rendered> render_with_and_without_line(const draw::DrawList& list, render::Renderer& renderer, size_t line = 0);

// The figure's pixels as the PNG draws it and (where pdftocairo is
// installed) as its PDF does, each with its format's name.
std::vector<std::pair<std::string, golden::Pixels>> png_and_pdf(const draw::DrawList& list, render::Renderer& renderer);

// Whether `a` is `b` within `tolerance` in each of red, green and blue.
bool same_colour(const draw::Rgba& a, const draw::Rgba& b, float tolerance = 0.06f);

// Whether `img` has ink at `q` that `bare` has not: a pixel beside it differs
// by more than 60 in a channel.
bool inked(const golden::Pixels& img, const golden::Pixels& bare, const draw::Vec2& q);

// The colour of the pixel at `q`.
draw::Rgba pixel_at(const golden::Pixels& img, const draw::Vec2& q);

}  // namespace geofig::vector

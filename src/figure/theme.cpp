#include "figure/theme.h"

#include <algorithm>
#include <cmath>

namespace geofig::figure {

using draw::Rgba;

namespace {

// The dark paper: a blue-black, as slide themes use (not pure black, which
// makes thin white strokes glare).
constexpr Rgba kDarkPaper{0x1e / 255.0f, 0x22 / 255.0f, 0x29 / 255.0f, 1};

// Relative luminance (WCAG 2): sRGB decoded to linear light, weighted.
double luminance(const Rgba& c) {
  const auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

bool is_neutral(const Rgba& c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) < 0.08f; }

Rgba mix(const Rgba& a, const Rgba& b, double t) {
  const auto m = [t](float x, float y) { return float(x + (y - x) * t); };
  return Rgba{m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), a.a};
}

Rgba grey(double v, float alpha) { return Rgba{float(v), float(v), float(v), alpha}; }

// The lecture palette's colours (styles/lecture.yaml) and the Okabe–Ito
// colour each becomes (Okabe & Ito, "Color Universal Design", 2002): by hue,
// blue to blue, red to vermillion, green to bluish green, and so on.
struct Swap {
  uint32_t lecture, okabe_ito;
};
constexpr Swap kOkabeIto[] = {
    {0x1f5fbf, 0x0072b2},  // blue -> blue
    {0xd6402b, 0xd55e00},  // red -> vermillion
    {0x2a9d3c, 0x009e73},  // green -> bluish green
    {0xe08a1e, 0xe69f00},  // orange -> orange
    {0x7b3fa0, 0xcc79a7},  // purple -> reddish purple
    {0x6fa8dc, 0x56b4e9},  // lightblue -> sky blue
    {0x9ecae1, 0x56b4e9},  // sky -> sky blue
    {0x1b8a8a, 0x009e73},  // teal -> bluish green
    {0xf2d39b, 0xf0e442},  // sand -> yellow
};

uint32_t rgb_of(const Rgba& c) {
  const auto byte = [](float v) { return uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

Rgba from_rgb(uint32_t rgb, float alpha) {
  return Rgba{float(rgb >> 16) / 255.0f, float((rgb >> 8) & 0xff) / 255.0f, float(rgb & 0xff) / 255.0f, alpha};
}

// Hue in degrees and lightness (HSL) of a colour.
void hue_lightness(const Rgba& c, double& hue, double& lightness) {
  const double hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b}), d = hi - lo;
  lightness = 0.5 * (hi + lo);
  if (d <= 0) {
    hue = 0;
    return;
  }
  if (hi == c.r) hue = 60 * std::fmod((c.g - c.b) / d + 6, 6.0);
  else if (hi == c.g) hue = 60 * ((c.b - c.r) / d + 2);
  else hue = 60 * ((c.r - c.g) / d + 4);
}

// The seven colours of Okabe and Ito's palette (black aside).
constexpr uint32_t kOkabeItoColours[] = {0xe69f00, 0x56b4e9, 0x009e73, 0xf0e442, 0x0072b2, 0xd55e00, 0xcc79a7};

// A lecture colour by the table; any other colour (not a grey) as the
// Okabe–Ito colour nearest in hue, lightness breaking ties (blue and sky
// blue share a hue).
Rgba okabe_ito(const Rgba& c) {
  const uint32_t rgb = rgb_of(c);
  for (const Swap& s : kOkabeIto) {
    if (s.lecture == rgb) return from_rgb(s.okabe_ito, c.a);
  }
  if (is_neutral(c)) return c;
  double hue, lightness;
  hue_lightness(c, hue, lightness);
  uint32_t best = kOkabeItoColours[0];
  double best_distance = 1e9;
  for (const uint32_t candidate : kOkabeItoColours) {
    double h, l;
    hue_lightness(from_rgb(candidate, 1), h, l);
    const double dh = std::min(std::abs(h - hue), 360 - std::abs(h - hue)) / 180.0;
    const double distance = 2 * dh + std::abs(l - lightness);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return from_rgb(best, c.a);
}

}  // namespace

double contrast_ratio(const Rgba& a, const Rgba& b) {
  const double la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Rgba themed_paper(scene::Theme theme, const Rgba& paper) {
  if (theme == scene::Theme::dark && paper == draw::kWhite) return kDarkPaper;
  return paper;
}

Rgba themed_ink(scene::Theme theme, const Rgba& ink, const Rgba& paper) {
  switch (theme) {
    case scene::Theme::lecture: return ink;
    case scene::Theme::dark: {
      // Greys turn over (black ink to near white); a colour keeps its hue;
      // either is then mixed with white until it reads on the paper.
      const Rgba start = is_neutral(ink) ? grey(0.93 - 0.8 * (ink.r + ink.g + ink.b) / 3.0, ink.a) : ink;
      Rgba c = start;
      for (int step = 1; step <= 20 && contrast_ratio(c, paper) < 4.5; ++step) c = mix(start, draw::kWhite, 0.05 * step);
      return c;
    }
    case scene::Theme::print:
      // A printer's one crisp ink; a grey stays a grey (construction lines),
      // no lighter than 45 % so it prints.
      return is_neutral(ink) ? grey(std::min(0.45, double(ink.r + ink.g + ink.b) / 3.0), ink.a) : Rgba{0, 0, 0, ink.a};
    case scene::Theme::colorblind: return okabe_ito(ink);
  }
  return ink;
}

Rgba themed_fill(scene::Theme theme, const Rgba& fill) {
  switch (theme) {
    case scene::Theme::lecture:
    case scene::Theme::dark: return fill;
    case scene::Theme::print: {
      // Lightness (luminance's perceptual cube root, as CIE L*) into 62–90 %
      // grey: a pale tint still shows, a dark one leaves the lines readable.
      const double l = std::cbrt(luminance(fill));
      return grey(0.62 + 0.28 * l, fill.a);
    }
    case scene::Theme::colorblind: return okabe_ito(fill);
  }
  return fill;
}

void apply_theme(scene::Theme theme, draw::DrawList& list) {
  if (theme == scene::Theme::lecture) return;
  list.background = themed_paper(theme, list.background);
  const Rgba paper = list.background;
  const auto ink = [&](Rgba& c) { c = themed_ink(theme, c, paper); };
  const auto surface = [&](draw::SurfaceStyle& s) {
    s.color = themed_fill(theme, s.color);
    ink(s.outline_color);
  };
  for (draw::Panel& p : list.panels) {
    for (auto& s : p.surfaces) surface(s);
    for (auto& m : p.meshes) surface(m);
    for (auto& l : p.polylines) ink(l.color);
    for (auto& a : p.arcs) ink(a.color);
    for (auto& a : p.arrows) ink(a.color);
    for (auto& q : p.points) ink(q.color);
    for (auto& l : p.labels) ink(l.color);
  }
}

}  // namespace geofig::figure

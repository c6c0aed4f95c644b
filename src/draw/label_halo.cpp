#include "draw/label_halo.h"

#include <algorithm>
#include <cmath>

namespace geofig::draw {

std::vector<InkRun> ink_runs(const LabelInk& ink) {
  std::vector<InkRun> runs;
  const auto& px = ink.pixels;
  for (size_t i = 0; i < px.size();) {
    size_t j = i + 1;
    while (j < px.size() && px[j].second == px[i].second && px[j].first == px[j - 1].first + 1) ++j;
    runs.push_back({px[i].second, px[i].first, px[j - 1].first});
    i = j;
  }
  return runs;
}

LabelHalo::LabelHalo(const Label& label, const LabelInk& glyphs, double px_per_pt) {
  // render/label_compositor.cpp: the coverage dilated by a disc of this radius.
  const int r = std::max(0, int(std::lround(label.halo_pt * px_per_pt)));
  if (glyphs.pixels.empty() || r == 0) return;
  x0_ = glyphs.x0 - r, y0_ = glyphs.y0 - r;
  width_ = glyphs.x1 - glyphs.x0 + 1 + 2 * r, height_ = glyphs.y1 - glyphs.y0 + 1 + 2 * r;
  auto mask = std::make_shared<std::vector<unsigned char>>(size_t(width_) * size_t(height_), 0);
  const auto at = [&](int x, int y) -> unsigned char& { return (*mask)[size_t(y - y0_) * size_t(width_) + size_t(x - x0_)]; };
  // The disc's half width on each of its rows; a run of glyph pixels along a
  // row (label_ink gives them row by row, left to right) then covers, on the
  // row dy from it, the span from its first pixel less that half width to its
  // last plus it: the union of the discs of its pixels, a span at a time.
  std::vector<int> half(size_t(2 * r + 1));
  for (int dy = -r; dy <= r; ++dy) {
    int w = 0;
    while ((w + 1) * (w + 1) + dy * dy <= r * r) ++w;
    half[size_t(dy + r)] = w;
  }
  for (const auto& [y, a, b] : ink_runs(glyphs)) {
    for (int dy = -r; dy <= r; ++dy) {
      const int w = half[size_t(dy + r)];
      std::fill(&at(a - w, y + dy), &at(b + w, y + dy) + 1, 1);
    }
  }
  for (const auto& [x, y] : glyphs.pixels) at(x, y) = 2;
  mask_ = std::move(mask);
}

bool LabelHalo::covers(int x, int y) const {
  if (x < x0_ || y < y0_ || x >= x0_ + width_ || y >= y0_ + height_) return false;
  return (*mask_)[size_t(y - y0_) * size_t(width_) + size_t(x - x0_)] == 1;
}

LabelHalo::Box LabelHalo::pixels_under(const InkStroke& s) const {
  // Clamped before the conversion: a stroke with no points has bounds of 1e300.
  const auto px = [](double v) { return int(std::clamp(v, -1e8, 1e8)); };
  return {std::max(x0_, px(std::floor(s.x0))), std::max(y0_, px(std::floor(s.y0))),
          std::min(x0_ + width_ - 1, px(std::ceil(s.x1))), std::min(y0_ + height_ - 1, px(std::ceil(s.y1)))};
}

bool LabelHalo::meets(const InkStroke& s) const {
  const Box b = pixels_under(s);
  return mask_ && b.xa <= b.xb && b.ya <= b.yb;
}

int LabelHalo::hidden_pixels(const InkStroke& s) const {
  if (!mask_) return 0;
  const auto [xa, ya, xb, yb] = pixels_under(s);
  const double reach = std::max(0.5, s.half_width);
  int hidden = 0;
  for (int y = ya; y <= yb; ++y) {
    for (int x = xa; x <= xb; ++x) {
      if (covers(x, y) && s.distance(Vec2(x + 0.5, y + 0.5)) <= reach) ++hidden;
    }
  }
  return hidden;
}

LabelHalo LabelHalo::moved(int dx, int dy) const {
  LabelHalo m = *this;
  m.x0_ += dx, m.y0_ += dy;
  return m;
}

double halo_hidden_threshold_px(double px_per_pt) { return px_per_pt * px_per_pt; }

const std::string* drawing_item(const DrawList& list, int id) {
  if (const auto i = list.label_items.find(id); i != list.label_items.end()) return &i->second;
  const auto i = list.object_at.find(id);
  return i == list.object_at.end() ? nullptr : &i->second;
}

bool halo_hides_ink(const DrawList& list, const Label& label, const LabelHalo& halo, const InkStroke& stroke,
                    double px_per_pt) {
  if (stroke.band || stroke.object_id == label.object_id || !halo.meets(stroke)) return false;
  const std::string *mine = drawing_item(list, label.object_id), *its = drawing_item(list, stroke.object_id);
  if (mine && its && *mine == *its) return false;
  return halo.hidden_pixels(stroke) > halo_hidden_threshold_px(px_per_pt);
}

}  // namespace geofig::draw

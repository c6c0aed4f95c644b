#include "draw/label_placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "draw/label_halo.h"
#include "draw/screen_ink.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

namespace {

// The eight sides, clockwise from above, and their directions on screen (y down).
constexpr std::array<Anchor, 8> kSides = {Anchor::above,      Anchor::above_right, Anchor::right, Anchor::below_right,
                                         Anchor::below,      Anchor::below_left,  Anchor::left,  Anchor::above_left};

int side_index(Anchor a) {
  for (int i = 0; i < 8; ++i) {
    if (kSides[size_t(i)] == a) return i;
  }
  return 1;  // above_right
}

// The places a label may take round its anchor: a side `step`s round from the
// preferred one (clockwise first) at `ring` times its offset, tried nearest
// first, where a step round counts 1 and a ring out 1.5: a neighbouring side,
// or the preferred side a little farther out, before the side opposite.
struct Candidate {
  int step, ring;
};
template <int kFirstRing, int kLastRing>
constexpr std::array<Candidate, 8 * (kLastRing - kFirstRing + 1)> candidates_nearest_first() {
  std::array<Candidate, 8 * (kLastRing - kFirstRing + 1)> c{};
  size_t n = 0;
  for (int twice = 0; n < c.size(); ++twice) {  // twice the distance, in half steps
    for (int ring = kFirstRing; ring <= kLastRing; ++ring) {
      for (int k = 0; k < 8; ++k) {
        const int step = (k + 1) / 2 * (k % 2 ? 1 : -1);
        if (2 * (step < 0 ? -step : step) + 3 * (ring - kFirstRing) == twice) c[n++] = {step, ring};
      }
    }
  }
  return c;
}
constexpr auto kCandidates = candidates_nearest_first<1, 3>();
// Farther out, for a label crowded where lines meet (a frame's origin, its
// axes and a body's edges all round it): tried only where every place above
// puts its glyphs on ink or its halo over another item's, and taken only
// where neither holds, so a label that sits well near its anchor never moves
// out this far.
constexpr int kFarthestRing = 6;
constexpr auto kFarCandidates = candidates_nearest_first<4, kFarthestRing>();

// Pixels of a panel marked as taken (kOn: by ink with a pixel's clearance, or
// by a label) or as near ink (kNear: within the halo's width of a stroke).
// Only a rectangle is kept, where the movable labels may go.
constexpr uint8_t kOn = 1, kNear = 2;

// What a candidate place costs: its glyph pixels on taken pixels (or outside
// the panel), then the strokes of other items its halo hides more of than
// lint allows (draw/label_halo.h: the one measure lint reports by), and then
// its glyph pixels near ink.
struct Cost {
  long on = 0, hidden = 0, near = 0;
  bool free() const { return on == 0 && hidden == 0 && near == 0; }
  bool operator<(const Cost& o) const {
    if (on != o.on) return on < o.on;
    return hidden != o.hidden ? hidden < o.hidden : near < o.near;
  }
};

class Grid {
 public:
  Grid(const Viewport& v, int x0, int y0, int x1, int y1)
      : v_(v), rx0_(std::max(v.x, x0)), ry0_(std::max(v.y, y0)), rx1_(std::min(v.x + v.width - 1, x1)),
        ry1_(std::min(v.y + v.height - 1, y1)), w_(std::max(0, rx1_ - rx0_ + 1)), h_(std::max(0, ry1_ - ry0_ + 1)),
        cells_(size_t(w_) * size_t(h_), 0) {}

  // Pixels within `on` of the stroke's edge are on it; within `near`, near it.
  void mark_stroke(const InkStroke& s, double on, double near) {
    const double r = s.half_width + std::max(on, near), r_on = s.half_width + on;
    for (const auto& [a, b] : s.segments) {
      const int x0 = std::max(rx0_, int(std::floor(std::max(-1e8, std::min(a.x(), b.x()) - r))));
      const int x1 = std::min(rx1_, int(std::ceil(std::min(1e8, std::max(a.x(), b.x()) + r))));
      const int y0 = std::max(ry0_, int(std::floor(std::max(-1e8, std::min(a.y(), b.y()) - r))));
      const int y1 = std::min(ry1_, int(std::ceil(std::min(1e8, std::max(a.y(), b.y()) + r))));
      const Vec2 ab = b - a;
      for (int y = y0; y <= y1; ++y) {
        // Only pixels near the part of the segment within r of this row can
        // be within r of it: a long slanted stroke tests a band, not its box.
        double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
        if (std::abs(ab.y()) > 1e-9) {
          const double ta = std::clamp((y + 0.5 - r - a.y()) / ab.y(), 0.0, 1.0);
          const double tb = std::clamp((y + 0.5 + r - a.y()) / ab.y(), 0.0, 1.0);
          lo = a.x() + std::min(ta, tb) * ab.x();
          hi = a.x() + std::max(ta, tb) * ab.x();
          if (lo > hi) std::swap(lo, hi);
        }
        const int row_x0 = std::max(x0, int(std::floor(std::max(-1e8, lo - r - 1))));
        const int row_x1 = std::min(x1, int(std::ceil(std::min(1e8, hi + r + 1))));
        for (int x = row_x0; x <= row_x1; ++x) {
          const double d = distance_to_segment(x + 0.5, y + 0.5, a, b);
          if (d <= r) set(x, y, d <= r_on ? kOn | kNear : kNear);
        }
      }
    }
  }
  // A label's glyphs with a pixel round them are taken, so labels keep apart;
  // within `near` of them, near, so two labels do not read as one (z z' set
  // side by side at one anchor reads zz').
  void mark_label(const LabelInk& ink, double near) {
    // The disc of radius `near` round each glyph pixel, as the half width of
    // each of its rows; then the 3 x 3 square round each, which is on.
    const int r = std::max(0, int(std::ceil(near)));
    std::vector<int> disc(size_t(2 * r + 1));
    for (int dy = -r; dy <= r; ++dy) {
      int w = -1;
      while (w + 1 <= r && double((w + 1) * (w + 1) + dy * dy) <= near * near) ++w;
      disc[size_t(dy + r)] = w;
    }
    dilate(ink, disc, kNear);
    dilate(ink, {1, 1, 1}, kOn | kNear);
  }
  // The ink's pixels (its runs), moved by (dx, dy), that are taken or
  // outside the panel, and near ink; a pixel of the panel outside the kept
  // rectangle is neither.
  Cost cost(const std::vector<InkRun>& ink, int dx, int dy) const {
    Cost c;
    for (const InkRun& r : ink) {
      const int y = r.y + dy, a = r.x0 + dx, b = r.x1 + dx;
      const long n = long(b) - a + 1;
      if (y < v_.y || y >= v_.y + v_.height) {
        c.on += n;
        continue;
      }
      const int ia = std::max(a, v_.x), ib = std::min(b, v_.x + v_.width - 1);
      c.on += n - std::max(0L, long(ib) - ia + 1);
      if (w_ <= 0 || y < ry0_ || y > ry1_) continue;
      const uint8_t* row = &cells_[size_t(y - ry0_) * size_t(w_)];
      for (int x = std::max(ia, rx0_), x1 = std::min(ib, rx1_); x <= x1; ++x) {
        c.on += row[x - rx0_] & kOn;
        c.near += (row[x - rx0_] & kNear) >> 1;
      }
    }
    return c;
  }

 private:
  bool kept(int x, int y) const { return x >= rx0_ && y >= ry0_ && x <= rx1_ && y <= ry1_; }
  // Marks every pixel within `half[dy + r]` across of a glyph pixel dy rows
  // away (r = half.size() / 2; a half width below 0 marks nothing on that
  // row), a run of the glyph's row at a time.
  void dilate(const LabelInk& ink, const std::vector<int>& half, uint8_t marks) {
    if (w_ <= 0 || h_ <= 0) return;
    const int r = int(half.size() / 2);
    for (const auto& [y, a, b] : ink_runs(ink)) {
      for (int dy = -r; dy <= r; ++dy) {
        const int w = half[size_t(dy + r)], row = y + dy;
        if (w < 0 || row < ry0_ || row > ry1_) continue;
        uint8_t* cells = &cells_[size_t(row - ry0_) * size_t(w_)];
        for (int x = std::max(rx0_, a - w), x1 = std::min(rx1_, b + w); x <= x1; ++x) cells[x - rx0_] |= marks;
      }
    }
  }
  void set(int x, int y, uint8_t marks) {
    if (kept(x, y)) cells_[size_t(y - ry0_) * size_t(w_) + size_t(x - rx0_)] |= marks;
  }

  Viewport v_;
  int rx0_, ry0_, rx1_, ry1_, w_, h_;
  std::vector<uint8_t> cells_;
};

void place_panel(const DrawList& list, Panel& panel, const ViewGeometry& seen, double px_per_pt) {
  if (panel.viewport.width <= 0 || panel.viewport.height <= 0) return;
  if (std::none_of(panel.labels.begin(), panel.labels.end(), [](const Label& l) { return l.movable; })) return;
  // Where any movable label may go: its anchor, its size and its farthest offsets round it.
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
  for (const Label& l : panel.labels) {
    if (!l.movable) continue;
    const Vec2 a = label_anchor_px(l, seen.view);
    const double reach = kFarthestRing * l.offset_pt * px_per_pt + std::max(l.bitmap.width, l.bitmap.height) + 2;
    if (!std::isfinite(a.x()) || !std::isfinite(a.y())) continue;
    x0 = std::min(x0, int(std::floor(std::clamp(a.x() - reach, -1e8, 1e8))));
    y0 = std::min(y0, int(std::floor(std::clamp(a.y() - reach, -1e8, 1e8))));
    x1 = std::max(x1, int(std::ceil(std::clamp(a.x() + reach, -1e8, 1e8))));
    y1 = std::max(y1, int(std::ceil(std::clamp(a.y() + reach, -1e8, 1e8))));
  }
  Grid grid(panel.viewport, x0, y0, x1, y1);
  // Glyphs keep off every stroke (a pixel beyond it, for the antialiasing)
  // and, where they can, their halo's width from it, so the halo does not
  // cut into a line beside the label.
  float halo_pt = 0;
  for (const Label& l : panel.labels) halo_pt = std::max(halo_pt, l.movable ? l.halo_pt : 0.0f);
  const std::vector<InkStroke> strokes = panel_ink(panel, seen, px_per_pt).strokes;
  for (const InkStroke& s : strokes) {
    // A faint band (a ruler's bar) leaves a label on it legible: near, never on.
    if (s.band) {
      grid.mark_stroke(s, -s.half_width - 1, 0.0);
    } else {
      grid.mark_stroke(s, 1.0, halo_pt * px_per_pt);
    }
  }
  // Two labels keep two halos apart where they can: a clear gap between words.
  const double apart_px = 2 * halo_pt * px_per_pt;
  for (const Label& l : panel.labels) {
    if (!l.movable) grid.mark_label(label_region(l, label_origin(l, label_anchor_px(l, seen.view), px_per_pt)), apart_px);
  }
  for (Label& l : panel.labels) {
    if (!l.movable) continue;
    const Vec2 anchor = label_anchor_px(l, seen.view);
    const int preferred = side_index(l.placement);
    const float offset = l.offset_pt;
    Anchor best_side = l.placement;
    float best_offset = offset;
    std::optional<Cost> best, preferred_cost;
    // The label as one region, its glyphs joined: a stroke between two of
    // them is on the label. The same pixels at every candidate, moved.
    const std::vector<InkRun> glyphs = ink_runs(label_region(l, Vec2::Zero()));
    const LabelHalo halo(l, label_ink(l, Vec2::Zero()), px_per_pt);
    const auto cost_at = [&](const Candidate& k) {
      l.placement = kSides[size_t((preferred + k.step + 8) % 8)];
      l.offset_pt = offset * float(k.ring);
      const Vec2 origin = label_origin(l, anchor, px_per_pt);
      const int dx = int(std::lround(origin.x())), dy = int(std::lround(origin.y()));
      Cost c = grid.cost(glyphs, dx, dy);
      const LabelHalo there = halo.moved(dx, dy);
      c.hidden = std::count_if(strokes.begin(), strokes.end(),
                               [&](const InkStroke& s) { return halo_hides_ink(list, l, there, s, px_per_pt); });
      return c;
    };
    for (const Candidate& k : kCandidates) {
      if (best && best->free()) break;
      const Cost c = cost_at(k);
      if (!preferred_cost) preferred_cost = c;
      if (!best || c < *best) {
        best = c;
        best_side = l.placement;
        best_offset = l.offset_pt;
      }
    }
    for (size_t i = 0; i < kFarCandidates.size() && (best->on > 0 || best->hidden > 0); ++i) {
      const Cost c = cost_at(kFarCandidates[i]);
      if (c.on == 0 && c.hidden == 0) {
        best = c;
        best_side = l.placement;
        best_offset = l.offset_pt;
      }
    }
    if (best->on > 0 && 2 * best->on >= preferred_cost->on) {
      // Nowhere off the ink, and nowhere much less on it: the preferred side stays.
      best_side = kSides[size_t(preferred)];
      best_offset = offset;
    }
    l.placement = best_side;
    l.offset_pt = best_offset;
    grid.mark_label(label_region(l, label_origin(l, anchor, px_per_pt)), apart_px);
  }
}

}  // namespace

void place_labels(SeenFigure& figure) {
  for (size_t i = 0; i < figure.list.panels.size(); ++i) place_panel_labels(figure, i);
}

void place_panel_labels(SeenFigure& figure, size_t panel) {
  place_panel(figure.list, figure.list.panels[panel], figure.views[panel], figure.px_per_pt());
}

}  // namespace geofig::draw

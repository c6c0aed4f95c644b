#include "cli/figure_lint.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/limits.h"
#include "draw/screen_shapes.h"
#include "draw/view_tessellation.h"
#include "render/label_compositor.h"

namespace geofig::cli {

using draw::Vec2;

namespace {

// A stroke on screen: its segments, half width, look and object.
struct ScreenStroke {
  std::vector<std::pair<Vec2, Vec2>> segments;
  double half_width = 0;
  draw::Rgba color;
  int object_id = 0;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;  // bounds, grown by the half width
  void add(const Vec2& a, const Vec2& b) {
    segments.push_back({a, b});
    for (const Vec2& p : {a, b}) {
      x0 = std::min(x0, p.x() - half_width); y0 = std::min(y0, p.y() - half_width);
      x1 = std::max(x1, p.x() + half_width); y1 = std::max(y1, p.y() + half_width);
    }
  }
};

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance_to_stroke(const Vec2& p, const ScreenStroke& s) {
  double d = 1e300;
  for (const auto& [a, b] : s.segments) d = std::min(d, distance_to_segment(p, a, b));
  return d;
}

// A label's ink on screen: the pixels its glyphs cover by half or more.
struct ScreenLabel {
  const draw::Label* label;
  int x0, y0;  // the bitmap's top-left pixel, as it is set
  std::vector<std::pair<int, int>> ink;
  int ix0 = 1 << 30, iy0 = 1 << 30, ix1 = -(1 << 30), iy1 = -(1 << 30);  // bounds of the ink
};

bool same_look(const ScreenStroke& a, const ScreenStroke& b) {
  const auto close = [](float u, float v) { return std::abs(u - v) < 0.02f; };
  return close(a.color.r, b.color.r) && close(a.color.g, b.color.g) && close(a.color.b, b.color.b) &&
         close(a.color.a, b.color.a) && std::abs(a.half_width - b.half_width) < 0.25;
}

class PanelLint {
 public:
  PanelLint(const draw::DrawList& list, const draw::Panel& panel, std::vector<LintFinding>& out)
      : list_(list), panel_(panel), out_(out), px_per_pt_(draw::points_to_pixels(1.0, list.dpi)),
        seen_(draw::tessellate_for_view(panel, px_per_pt_)) {}

  void run() {
    collect_strokes();
    collect_labels();
    labels_on_strokes_and_labels();
    coincident_strokes();
    zero_arcs();
  }

 private:
  const std::string& name(int id) const {
    static const std::string unnamed = "an object";
    const auto it = list_.object_names.find(id);
    return it == list_.object_names.end() ? unnamed : it->second;
  }
  void report(int id, std::string message) {
    if (reported_.insert({id, message}).second) out_.push_back({id, std::move(message)});
  }
  bool inside(const Vec2& p) const {
    const draw::Viewport& v = panel_.viewport;
    return p.x() >= v.x - 0.5 && p.y() >= v.y - 0.5 && p.x() <= v.x + v.width + 0.5 && p.y() <= v.y + v.height + 0.5;
  }
  bool same_item(int a, int b) const {
    const auto i = list_.object_at.find(a), j = list_.object_at.find(b);
    return i != list_.object_at.end() && j != list_.object_at.end() && i->second == j->second;
  }
  void outside_panel(int id) { report(id, name(id) + " is cut at the edge of its panel"); }

  void collect_strokes() {
    const draw::LineArt art = draw::line_art(panel_, seen_);
    for (const draw::Polyline* l : art.strokes) {
      ScreenStroke s;
      s.half_width = 0.5 * l->width_pt * px_per_pt_;
      s.color = l->color;
      s.object_id = l->object_id;
      const size_t n = l->closed ? l->points.size() : l->points.size() - (l->points.empty() ? 0 : 1);
      for (size_t i = 0; i < n; ++i) {
        draw::ScreenPoint a, b;
        if (!draw::project_segment(seen_.view, l->points[i], l->points[(i + 1) % l->points.size()], a, b)) continue;
        s.add(a.xy, b.xy);
        if (!inside(a.xy) || !inside(b.xy)) outside_panel(l->object_id);
      }
      if (!s.segments.empty()) strokes_.push_back(std::move(s));
    }
    for (const draw::Arrow* a : art.arrows) {
      const auto shape = draw::flat_arrow_shape(*a, seen_.view, px_per_pt_);
      if (!shape) continue;
      ScreenStroke s;
      s.half_width = 0.5 * a->shaft_width_pt * px_per_pt_;
      s.color = a->color;
      s.object_id = a->object_id;
      if (shape->has_shaft) s.add(shape->from.xy, shape->shaft_end.xy);
      // The head as the strokes of its outline: a label on it is on the arrow.
      s.add(shape->tip.xy, shape->base_left);
      s.add(shape->base_left, shape->base_right);
      s.add(shape->base_right, shape->tip.xy);
      for (const Vec2& p : {shape->from.xy, shape->tip.xy}) {
        if (!inside(p)) outside_panel(a->object_id);
      }
      strokes_.push_back(std::move(s));
    }
    for (const draw::Point* p : art.points) {
      const Vec2 q = draw::pixel_of(panel_.camera, panel_.viewport, p->position);
      if (!inside(q)) outside_panel(p->object_id);
      ScreenStroke s;  // a point is a stroke of no length, as wide as the point
      s.half_width = p->radius_pt * px_per_pt_;
      s.color = p->color;
      s.object_id = p->object_id;
      s.add(q, q);
      points_.push_back(std::move(s));
    }
  }

  void collect_labels() {
    const draw::Viewport& vp = panel_.viewport;
    for (const draw::Label& l : panel_.labels) {
      const Vec2 a = l.in_pixels ? Vec2(l.anchor.head<2>()) : Vec2(seen_.view.world_to_pixel(l.anchor).head<2>());
      const Vec2 o = render::label_origin(l, a, px_per_pt_);
      if (!render::label_fits(vp, list_.width_px, list_.height_px, l, o)) {
        report(l.object_id, render::clipped_label_warning(l));
      }
      ScreenLabel s{&l, int(std::lround(o.x())), int(std::lround(o.y())), {}};
      const auto& b = l.bitmap;
      for (int y = 0; y < b.height; ++y) {
        for (int x = 0; x < b.width; ++x) {
          if (b.coverage[size_t(y) * size_t(b.width) + size_t(x)] < 128) continue;
          const int px = s.x0 + x, py = s.y0 + y;
          s.ink.push_back({px, py});
          s.ix0 = std::min(s.ix0, px); s.iy0 = std::min(s.iy0, py); s.ix1 = std::max(s.ix1, px); s.iy1 = std::max(s.iy1, py);
        }
      }
      if (!s.ink.empty()) labels_.push_back(std::move(s));
    }
  }

  // A glyph's ink within a stroke (its pixel centre inside the stroke's
  // width): the label is on the stroke. Another label's ink on the same pixel: on it.
  void labels_on_strokes_and_labels() {
    for (size_t i = 0; i < labels_.size(); ++i) {
      const ScreenLabel& l = labels_[i];
      for (const std::vector<ScreenStroke>* group : {&strokes_, &points_}) {
        for (const ScreenStroke& s : *group) {
          // A faint band (a ruler's) under a label leaves it legible: only
          // ink of half opacity or more counts.
          if (s.color.a < 0.5f) continue;
          if (s.x1 < l.ix0 || s.x0 > l.ix1 + 1 || s.y1 < l.iy0 || s.y0 > l.iy1 + 1) continue;
          for (const auto& [x, y] : l.ink) {
            if (distance_to_stroke(Vec2(x + 0.5, y + 0.5), s) <= s.half_width) {
              report(l.label->object_id, "label " + base::quoted(l.label->text) + " lies on " + name(s.object_id));
              break;
            }
          }
        }
      }
      for (size_t j = 0; j < i; ++j) {
        const ScreenLabel& m = labels_[j];
        if (m.ix1 < l.ix0 || m.ix0 > l.ix1 || m.iy1 < l.iy0 || m.iy0 > l.iy1) continue;
        const std::set<std::pair<int, int>> other(m.ink.begin(), m.ink.end());
        if (std::any_of(l.ink.begin(), l.ink.end(), [&](const auto& p) { return other.count(p) > 0; })) {
          report(l.label->object_id, "label " + base::quoted(l.label->text) + " overprints label " + base::quoted(m.label->text));
        }
      }
    }
  }

  // Two strokes of one colour and width along each other for 12 px or more,
  // within a quarter of their width: one hides the other.
  void coincident_strokes() {
    for (size_t i = 0; i < strokes_.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        const ScreenStroke& a = strokes_[i];
        const ScreenStroke& b = strokes_[j];
        // Strokes of one item (a diagram's own rims, glued edges) are its construction.
        if (a.object_id == b.object_id || same_item(a.object_id, b.object_id) || !same_look(a, b)) continue;
        if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
        const double tolerance = std::max(0.75, 0.5 * a.half_width);
        double run = 0, best = 0;
        for (const auto& [p, q] : a.segments) {
          const double len = (q - p).norm();
          const int n = std::max(1, int(std::ceil(len / 1.0)));
          for (int k = 0; k < n; ++k) {
            const Vec2 x = p + (q - p) * ((k + 0.5) / n);
            run = distance_to_stroke(x, b) <= tolerance ? run + len / n : 0;
            best = std::max(best, run);
          }
        }
        if (best >= 12) report(a.object_id, name(a.object_id) + " is drawn on top of " + name(b.object_id) + ", which looks the same");
      }
    }
  }

  void zero_arcs() {
    for (const draw::Arc& a : panel_.arcs) {
      const double px = std::abs(a.angle) * a.radius * draw::pixels_per_unit(panel_.camera, panel_.viewport, a.center);
      if (!(px >= 1)) report(a.object_id, name(a.object_id) + " is an arc of no length on the figure (" +
                                             std::to_string(int(std::lround(px * 100))) + "/100 px)");
    }
  }

  const draw::DrawList& list_;
  const draw::Panel& panel_;
  std::vector<LintFinding>& out_;
  double px_per_pt_;
  draw::ViewGeometry seen_;
  std::vector<ScreenStroke> strokes_, points_;
  std::vector<ScreenLabel> labels_;
  std::set<std::pair<int, std::string>> reported_;
};

}  // namespace

std::vector<LintFinding> lint_figure(const draw::DrawList& list) {
  std::vector<LintFinding> out;
  for (const draw::Panel& panel : list.panels) {
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    PanelLint(list, panel, out).run();
  }
  return out;
}

}  // namespace geofig::cli

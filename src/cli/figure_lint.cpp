#include "cli/figure_lint.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/limits.h"
#include "cli/lint_faces.h"
#include "draw/label_halo.h"
#include "draw/screen_ink.h"
#include "render/label_compositor.h"

namespace geofig::cli {

using draw::Vec2;

namespace {

bool same_look(const draw::InkStroke& a, const draw::InkStroke& b) {
  const auto close = [](float u, float v) { return std::abs(u - v) < 0.02f; };
  return close(a.color.r, b.color.r) && close(a.color.g, b.color.g) && close(a.color.b, b.color.b) &&
         close(a.color.a, b.color.a) && std::abs(a.half_width - b.half_width) < 0.25;
}

class PanelLint {
 public:
  PanelLint(const draw::DrawList& list, const draw::Panel& panel, const draw::ViewGeometry& seen,
            const std::set<int>& framed, std::vector<LintFinding>& out)
      : list_(list), panel_(panel), framed_(framed), out_(out), px_per_pt_(draw::points_to_pixels(1.0, list.dpi)), seen_(seen),
        ink_(draw::panel_ink(panel, seen_, px_per_pt_)),
        faces_(panel, seen, [this](int id) {
          const std::string* item = item_of(id);
          return item ? *item : "#" + std::to_string(id);
        }) {}

  void run() {
    for (int id : ink_.cut) report(id, name(id) + " is cut at the edge of its panel");
    collect_labels();
    labels_on_strokes_and_labels();
    coincident_strokes();
    zero_arcs();
  }

 private:
  struct PlacedLabel {
    const draw::Label* label;
    draw::LabelInk ink;
    draw::LabelHalo halo;  // of its glyphs, as painted
  };

  // What the scene calls the object: its name, or, for an item with none, the
  // item and where it is written ("segment at f.yaml:5:5"), never the
  // counter that tells it from its kind's others ("segment #1 (segment at …)").
  std::string name(int id) const {
    const auto it = list_.object_names.find(id);
    if (it == list_.object_names.end()) return "an object";
    const std::string& n = it->second;
    const size_t hash = n.find(" #"), open = n.find(" (");
    if (hash != std::string::npos && open != std::string::npos && hash < open && n.back() == ')' &&
        n.find_first_not_of("0123456789", hash + 2) == open) {
      return n.substr(open + 2, n.size() - open - 3);
    }
    return n;
  }
  void report(int id, std::string message) {
    if (reported_.insert({id, message}).second) out_.push_back({id, std::move(message)});
  }
  // Where the item that drew the object stands: a label's own place is its
  // string's, its item the one it labels.
  const std::string* item_of(int id) const { return draw::drawing_item(list_, id); }
  bool same_item(int a, int b) const {
    const std::string *i = item_of(a), *j = item_of(b);
    return i && j && *i == *j;
  }

  void collect_labels() {
    for (const draw::Label& l : panel_.labels) {
      const Vec2 o = draw::label_origin(l, draw::label_anchor_px(l, seen_.view), px_per_pt_);
      if (!framed_.count(l.object_id) && !render::label_fits(panel_.viewport, list_.width_px, list_.height_px, l, o)) {
        report(l.object_id, render::clipped_label_warning(l));
      }
      // The label as a reader sees it, one region: a stroke between two of its glyphs is on it.
      draw::LabelInk ink = draw::label_region(l, o);
      if (!ink.pixels.empty()) labels_.push_back({&l, std::move(ink), draw::LabelHalo(l, draw::label_ink(l, o), px_per_pt_)});
    }
  }

  // A glyph's ink within a stroke (its pixel centre inside the stroke's
  // width): the label is on the stroke. Another label's ink on the same pixel: on it.
  void labels_on_strokes_and_labels() {
    for (size_t i = 0; i < labels_.size(); ++i) {
      const PlacedLabel& l = labels_[i];
      for (const draw::InkStroke& s : ink_.strokes) {
        if (s.band) continue;  // legible over it
        if (lies_on(l.ink, s)) {
          report(l.label->object_id, "label " + base::quoted(l.label->text) + " lies on " + name(s.object_id));
        } else if (draw::halo_hides_ink(list_, *l.label, l.halo, s, px_per_pt_)) {
          // The measure placement ranks its places by: a label lint reports here was left there only
          // where placement found no place without.
          report(l.label->object_id, "the halo of label " + base::quoted(l.label->text) + " hides part of " + name(s.object_id));
        }
      }
      for (size_t j = 0; j < i; ++j) {
        const PlacedLabel& m = labels_[j];
        if (m.ink.x1 < l.ink.x0 || m.ink.x0 > l.ink.x1 || m.ink.y1 < l.ink.y0 || m.ink.y0 > l.ink.y1) continue;
        const std::set<std::pair<int, int>> other(m.ink.pixels.begin(), m.ink.pixels.end());
        if (std::any_of(l.ink.pixels.begin(), l.ink.pixels.end(), [&](const auto& p) { return other.count(p) > 0; })) {
          report(l.label->object_id, "label " + base::quoted(l.label->text) + " overprints label " + base::quoted(m.label->text));
          continue;
        }
        // Within the other's halo, the white knocks out glyph ink: one label
        // erases a piece of the other (a subscript touching an "=").
        if (within_halo(l.ink, m.ink, std::max(l.label->halo_pt, m.label->halo_pt) * px_per_pt_)) {
          report(l.label->object_id, "label " + base::quoted(l.label->text) + " lies in the halo of label " +
                                         base::quoted(m.label->text) + ", which erases part of it");
        }
      }
    }
  }

  // A glyph pixel of the label within the stroke's width (its centre inside).
  static bool lies_on(const draw::LabelInk& ink, const draw::InkStroke& s) {
    if (s.x1 < ink.x0 || s.x0 > ink.x1 + 1 || s.y1 < ink.y0 || s.y0 > ink.y1 + 1) return false;
    return std::any_of(ink.pixels.begin(), ink.pixels.end(),
                       [&](const auto& p) { return s.distance(Vec2(p.first + 0.5, p.second + 0.5)) <= s.half_width; });
  }

  // Some pixel of `a` within `radius` of one of `b`'s (not on it).
  static bool within_halo(const draw::LabelInk& a, const draw::LabelInk& b, double radius) {
    const int r = int(std::ceil(radius));
    if (a.x1 + r < b.x0 || b.x1 + r < a.x0 || a.y1 + r < b.y0 || b.y1 + r < a.y0) return false;
    std::set<std::pair<int, int>> near;
    for (const auto& [x, y] : b.pixels) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy <= radius * radius) near.insert({x + dx, y + dy});
        }
      }
    }
    return std::any_of(a.pixels.begin(), a.pixels.end(), [&](const auto& p) { return near.count(p) > 0; });
  }

  // Two strokes of one colour and width along each other for 12 px or more,
  // within a quarter of their width: one hides the other.
  void coincident_strokes() {
    const auto& st = ink_.strokes;
    for (size_t i = 0; i < st.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        const draw::InkStroke& a = st[i];
        const draw::InkStroke& b = st[j];
        if (a.point || b.point) continue;
        // Strokes of one item (a diagram's own rims, glued edges) are its construction.
        if (a.object_id == b.object_id || same_item(a.object_id, b.object_id) || !same_look(a, b)) continue;
        if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
        const double tolerance = std::max(0.75, 0.5 * a.half_width);
        double run = 0, best = 0;
        Vec2 run_start = Vec2::Zero(), best_start = Vec2::Zero(), best_end = Vec2::Zero();  // the longest run along b
        for (const auto& [p, q] : a.segments) {
          const double len = (q - p).norm();
          const int n = std::max(1, int(std::ceil(len)));
          for (int k = 0; k < n; ++k) {
            const Vec2 x = p + (q - p) * ((k + 0.5) / n);
            if (b.distance(x) > tolerance) {
              run = 0;
              continue;
            }
            if (run == 0) run_start = x;
            run += len / n;
            if (run > best) {
              best = run;
              best_start = run_start;
              best_end = x;
            }
          }
        }
        if (best < 12) continue;
        // Two faces' outlines along the edge they share: drawn twice, read once.
        const Vec2 middle = 0.5 * (best_start + best_end);
        if (faces_.only_share_an_edge(a.object_id, b.object_id, middle, best_end - best_start, std::max(a.half_width, b.half_width))) {
          continue;
        }
        report(a.object_id, name(a.object_id) + " is drawn on top of " + name(b.object_id) + ", which looks the same");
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
  const std::set<int>& framed_;  // labels the fit's note names
  std::vector<LintFinding>& out_;
  double px_per_pt_;
  const draw::ViewGeometry& seen_;
  draw::PanelInk ink_;
  PanelFaces faces_;
  std::vector<PlacedLabel> labels_;
  std::set<std::pair<int, std::string>> reported_;
};

}  // namespace

std::vector<LintFinding> lint_figure(const draw::SeenFigure& figure, const std::set<int>& framed_elsewhere) {
  std::vector<LintFinding> out;
  // What no framing shows, as the fit found it (draw/camera_fit_loop.h).
  std::set<int> framed = framed_elsewhere;
  for (const draw::FramingNote& n : figure.framing) {
    out.push_back({n.object_id, n.message});
    framed.insert(n.object_id);
  }
  for (size_t i = 0; i < figure.list.panels.size(); ++i) {
    const draw::Panel& panel = figure.list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    PanelLint(figure.list, panel, figure.views[i], framed, out).run();
  }
  return out;
}

}  // namespace geofig::cli

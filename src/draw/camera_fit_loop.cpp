#include "draw/camera_fit_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "base/limits.h"
#include "draw/camera_fit.h"
#include "draw/label_placement.h"
#include "draw/screen_ink.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

namespace {

// Rounds of fit and placement before the last, which fits every side tried.
constexpr int kRounds = 4;

// Where a panel's labels are: each one's side and offset.
using Sides = std::vector<std::pair<Anchor, float>>;

Sides sides_of(const Panel& p) {
  Sides s;
  for (const Label& l : p.labels) s.emplace_back(l.placement, l.offset_pt);
  return s;
}

Panel with_sides(Panel p, const Sides& s) {
  for (size_t j = 0; j < p.labels.size() && j < s.size(); ++j) std::tie(p.labels[j].placement, p.labels[j].offset_pt) = s[j];
  return p;
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.ortho_height == b.ortho_height;
}

// One fitted panel: its marks in every step, at the sides tried.
struct Job {
  size_t panel;
  PanelFit fit;
  FitMargins margins;
  Viewport viewport;
  Camera camera;
  std::vector<Panel> shown;  // the panels whose marks these are (marks point at their labels)
  std::vector<ContentMark> marks;
  std::optional<double> scale;
};

// The smallest scale that frames the job; labels that no framing can hold
// are left out, the one reaching farthest beyond the panel first, until the
// rest fit: the drawing is never cut for a label.
void find_scale(Job& j) {
  for (;;) {
    j.scale = fit_scale(j.camera, j.viewport, j.marks, j.margins);
    if (j.scale) return;
    const ContentMark* worst = nullptr;
    double reach = 0;
    for (const ContentMark& m : j.marks) {
      if (!m.label) continue;
      const double r = std::max((m.left + m.right) / j.viewport.width, (m.up + m.down) / j.viewport.height);
      if (!worst || r > reach) worst = &m, reach = r;
    }
    if (!worst) return;  // nothing to frame, or all at one point: the camera stays as written
    const Label* l = worst->label;
    std::erase_if(j.marks, [&](const ContentMark& m) { return m.label && m.label->object_id == l->object_id && m.label->text == l->text; });
  }
}

// The cameras of the jobs, the panels of one share at one scale.
void frame(std::vector<Job>& jobs) {
  for (Job& j : jobs) find_scale(j);
  std::map<std::pair<int, size_t>, double> shared;  // (share, row or panel) -> the largest scale
  const auto key = [](const Job& j) -> std::pair<int, size_t> {
    switch (j.fit.share) {
      case FitShare::none: return {0, j.panel};
      case FitShare::row: return {1, size_t(j.fit.row)};
      case FitShare::figure: return {2, 0};
    }
    return {0, j.panel};
  };
  for (const Job& j : jobs) {
    if (j.scale) shared[key(j)] = std::max(shared[key(j)], *j.scale);
  }
  for (Job& j : jobs) {
    if (!j.scale) continue;
    // At the shared scale, or, where even that is too large a view for its
    // widest labels to stay in (the rest would shrink past them), its own.
    // The panel that sets the share's scale is framed as it is alone (its
    // scale, taken back to a view, could miss the fit by a rounding).
    const double scale = shared[key(j)];
    if (scale <= *j.scale || !fit_camera(j.camera, j.viewport, j.marks, j.margins, scale)) {
      fit_camera(j.camera, j.viewport, j.marks, j.margins);
    }
  }
}

// The jobs for the fitted panels, their labels at `sides[k][i]` (every set
// given, for the last round) in step k.
std::vector<Job> jobs_for(const std::vector<DrawList>& steps, const std::vector<std::optional<PanelFit>>& fits,
                          const std::vector<std::vector<std::vector<Sides>>>& sides, double px_per_pt) {
  std::vector<Job> jobs;
  for (size_t i = 0; i < fits.size() && i < steps.front().panels.size(); ++i) {
    if (!fits[i]) continue;
    const Panel& first = steps.front().panels[i];
    Job j{i, *fits[i], panel_margins(first, px_per_pt, fits[i]->margin_px), first.viewport, first.camera, {}, {}, {}};
    for (size_t k = 0; k < steps.size(); ++k) {
      for (const Sides& s : sides[k][i]) j.shown.push_back(with_sides(steps[k].panels[i], s));
    }
    for (const Panel& p : j.shown) {
      const std::vector<ContentMark> m = panel_content(p, px_per_pt);
      j.marks.insert(j.marks.end(), m.begin(), m.end());
    }
    jobs.push_back(std::move(j));
  }
  return jobs;
}

// The scene's word for a side.
const char* side_word(Anchor a) {
  switch (a) {
    case Anchor::center: return "center";
    case Anchor::above: return "above";
    case Anchor::below: return "below";
    case Anchor::left: return "left";
    case Anchor::right: return "right";
    case Anchor::above_left: return "above_left";
    case Anchor::above_right: return "above_right";
    case Anchor::below_left: return "below_left";
    case Anchor::below_right: return "below_right";
  }
  return "above_right";
}

bool inside(const Viewport& v, const Vec2& o, const LabelBitmap& b) {
  return o.x() >= v.x && o.y() >= v.y && o.x() + b.width <= v.x + v.width && o.y() + b.height <= v.y + v.height;
}

std::string pixels_and_mm(double px, double dpi) {
  const long p = std::lround(std::ceil(px));
  char mm[32];
  std::snprintf(mm, sizeof mm, "%.1f", 25.4 * double(p) / dpi);
  return std::to_string(p) + " px (" + mm + " mm)";
}

// What a label that runs out of its fitted panel needs: said in its words.
std::string runs_out(const Label& l, const Panel& p, const ViewTransform& view, const FitMargins& m, double px_per_pt,
                     double dpi) {
  const std::string name = "label " + base::quoted(l.text);
  const double room_w = p.viewport.width - m.left - m.right, room_h = p.viewport.height - m.top - m.bottom;
  if (l.bitmap.width > room_w) {
    return name + " is " + std::to_string(l.bitmap.width) + " px wide, more than the " + std::to_string(long(room_w)) +
           " px between its panel's margins: no framing shows it whole; a shorter label, or a panel " +
           pixels_and_mm(l.bitmap.width - room_w, dpi) + " wider, would fit";
  }
  if (l.bitmap.height > room_h) {
    return name + " is " + std::to_string(l.bitmap.height) + " px high, more than the " + std::to_string(long(room_h)) +
           " px between its panel's margins: no framing shows it whole; a lower label, or a panel " +
           pixels_and_mm(l.bitmap.height - room_h, dpi) + " higher, would fit";
  }
  std::string free;
  Label at = l;
  for (Anchor a : {Anchor::above, Anchor::above_right, Anchor::right, Anchor::below_right, Anchor::below,
                   Anchor::below_left, Anchor::left, Anchor::above_left}) {
    at.placement = a;
    if (inside(p.viewport, label_origin(at, label_anchor_px(at, view), px_per_pt), at.bitmap)) {
      free += std::string(free.empty() ? "" : ", ") + side_word(a);
    }
  }
  return name + " runs out of its panel at placement " + side_word(l.placement) +
         ": no framing shows it whole beside the rest of the panel; " +
         (free.empty() ? "a shorter label, or a wider panel, would fit"
                       : "placement " + free + " would fit in this framing, or a shorter label, or a wider panel");
}

}  // namespace

std::vector<SeenFigure> fit_and_place(std::vector<DrawList> steps, const std::vector<std::optional<PanelFit>>& fits) {
  std::vector<SeenFigure> seen;
  if (steps.empty()) return seen;
  const double px_per_pt = points_to_pixels(1.0, steps.front().dpi);
  const size_t n = steps.front().panels.size();
  // tried[k][i]: the sides step k's panel i was fitted at, every round's.
  std::vector<std::vector<std::vector<Sides>>> tried(steps.size(), std::vector<std::vector<Sides>>(n));
  for (size_t k = 0; k < steps.size(); ++k) {
    for (size_t i = 0; i < n; ++i) tried[k][i].push_back(sides_of(steps[k].panels[i]));
  }
  const auto latest = [&] {
    auto last = tried;
    for (auto& step : last) {
      for (auto& panel : step) panel.erase(panel.begin(), panel.end() - 1);
    }
    return last;
  };
  std::vector<Job> jobs = jobs_for(steps, fits, tried, px_per_pt);
  frame(jobs);
  for (DrawList& list : steps) {
    DrawList fitted = list;
    for (const Job& j : jobs) fitted.panels[j.panel].camera = j.camera;
    seen.push_back(see_figure(std::move(fitted)));
    place_labels(seen.back());
  }
  for (int round = 1; round <= kRounds && !jobs.empty(); ++round) {
    bool moved = false;
    for (const Job& j : jobs) {
      for (size_t k = 0; k < steps.size(); ++k) {
        const Sides placed = sides_of(seen[k].list.panels[j.panel]);
        if (placed == tried[k][j.panel].back()) continue;
        tried[k][j.panel].push_back(placed);
        moved = true;
      }
    }
    if (!moved) break;  // placed where they were fitted: a fixed point
    // The last round frames every side each label took, so it ends in one.
    std::vector<Job> next = jobs_for(steps, fits, round == kRounds ? tried : latest(), px_per_pt);
    frame(next);
    bool refitted = false;
    for (size_t q = 0; q < next.size(); ++q) {
      if (same_camera(next[q].camera, jobs[q].camera)) continue;
      refitted = true;
      const size_t i = next[q].panel;
      for (size_t k = 0; k < steps.size(); ++k) {
        // From the sides the labels prefer, against the new view.
        seen[k].list.panels[i] = steps[k].panels[i];
        seen[k].list.panels[i].camera = next[q].camera;
        seen[k].views[i] = tessellate_for_view(seen[k].list.panels[i], px_per_pt);
        place_panel_labels(seen[k], i);
      }
    }
    jobs = std::move(next);
    if (!refitted) break;
  }
  // What no framing shows: said once per label, whatever the step.
  std::set<std::pair<int, std::string>> said;
  for (const Job& j : jobs) {
    for (SeenFigure& s : seen) {
      const Panel& p = s.list.panels[j.panel];
      for (const Label& l : p.labels) {
        if (l.in_pixels) continue;
        const Vec2 o = label_origin(l, label_anchor_px(l, s.views[j.panel].view), px_per_pt);
        if (inside(p.viewport, o, l.bitmap) || !said.insert({l.object_id, l.text}).second) continue;
        s.framing.push_back({l.object_id, runs_out(l, p, s.views[j.panel].view, j.margins, px_per_pt, s.list.dpi)});
      }
    }
  }
  return seen;
}

}  // namespace geofig::draw

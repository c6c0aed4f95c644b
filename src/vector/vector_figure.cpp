#include "vector/vector_figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "base/limits.h"
#include "draw/look.h"
#include "draw/screen_ink.h"
#include "render/label_compositor.h"
#include "vector/ink_pieces.h"
#include "vector/label_fonts.h"
#include "vector/latex_overlay.h"
#include "vector/svg_alt.h"
#include "vector/svg_ids.h"
#include "vector/svg_text.h"

namespace geofig::vector {

using draw::Vec2;

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

void set_color(cairo_t* cr, const draw::Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// Cairo images made from the figure's surface images, once each: the halos
// paint the surfaces again (halo_source), and a PDF holds an image once when
// it is the same Cairo surface.
struct ImageSource {
  SurfacePtr surface;
  int x0 = 0, y0 = 0;  // where the image's first non-clear pixel box starts
};
using ImageSources = std::map<const render::Image*, ImageSource>;

// A premultiplied RGBA image (render::Image) cut to where it is not clear, as
// a Cairo image (premultiplied ARGB in native words); no surface when it is clear throughout.
ImageSource image_source(const render::Image& image) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.pixel(x, y)[3] == 0) continue;
      x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {};
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  check(cairo_surface_status(s.get()), "image");
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + size_t(y) * size_t(stride));
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = image.pixel(x0 + x, y0 + y);
      row[x] = uint32_t(p[3]) << 24 | uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | uint32_t(p[2]);
    }
  }
  cairo_surface_mark_dirty(s.get());
  return {std::move(s), x0, y0};
}

// The image, its corner at (at_x, at_y); made once per image with `sources`.
void paint_image(cairo_t* cr, const render::Image& image, int at_x, int at_y, ImageSources* sources = nullptr) {
  ImageSource made;
  const ImageSource* src = &made;
  if (sources) {
    auto it = sources->find(&image);
    if (it == sources->end()) it = sources->emplace(&image, image_source(image)).first;
    src = &it->second;
  } else {
    made = image_source(image);
  }
  if (!src->surface) return;
  cairo_set_source_surface(cr, src->surface.get(), at_x + src->x0, at_y + src->y0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_paint(cr);
}

void clip_to(cairo_t* cr, const draw::Viewport& v) {
  cairo_reset_clip(cr);
  cairo_rectangle(cr, v.x, v.y, v.width, v.height);
  cairo_clip(cr);
}

// Whether a dash pattern is on at arc length s.
bool dash_on_at(const std::vector<double>& dash, double s) {
  double period = 0;
  for (double d : dash) period += d;
  if (dash.empty() || period <= 0) return true;
  double m = std::fmod(s, period);
  for (size_t i = 0; i < dash.size(); ++i) {
    if (m < dash[i]) return i % 2 == 0;
    m -= dash[i];
  }
  return true;
}

// A run as one stroke of its colour. Dashes end square, as the PNG's do; the
// path's own ends are round, and a cut where the run goes behind something is
// square. A solid run has round caps, the one at a cut clipped away; a dashed
// one is square-capped, with a disc where a path's end falls in a dash (not
// for a translucent dash, where the disc would darken its overlap: a
// translucent run is drawn opaque in a group, draw_pass_pieces, and has it).
void stroke_run(cairo_t* cr, const StrokeRun& s, const draw::Rgba& color) {
  double length = 0;
  for (size_t i = 1; i < s.points.size(); ++i) length += (s.points[i] - s.points[i - 1]).norm();
  const bool closed = s.points.size() > 2 && (s.points.back() - s.points.front()).norm() < 1e-9;
  const bool dashed = !s.dash_px.empty();
  const double hw = 0.5 * s.width_px;
  cairo_save(cr);
  if (!dashed && !closed && !(s.round_start && s.round_end)) {
    // Everything but a box just past each cut end, where the round cap would be.
    double x0, y0, x1, y1;
    cairo_clip_extents(cr, &x0, &y0, &x1, &y1);
    cairo_new_path(cr);
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    for (const bool start : {true, false}) {
      if (start ? s.round_start : s.round_end) continue;
      const Vec2 end = start ? s.points.front() : s.points.back();
      const Vec2 prev = start ? s.points[1] : s.points[s.points.size() - 2];
      if ((end - prev).norm() < 1e-12) continue;
      const Vec2 d = (end - prev).normalized(), n(-d.y(), d.x());
      const double e = hw + 1;
      const Vec2 a = end - n * e, b = end + d * e - n * e, c = end + d * e + n * e, f = end + n * e;
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
      cairo_line_to(cr, c.x(), c.y());
      cairo_line_to(cr, f.x(), f.y());
      cairo_close_path(cr);
    }
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_clip(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  }
  set_color(cr, color);
  cairo_new_path(cr);
  cairo_move_to(cr, s.points[0].x(), s.points[0].y());
  for (size_t i = 1; i < s.points.size(); ++i) {
    Vec2 p = s.points[i];
    // Cairo writes a closed axis-aligned path into a PDF as a rectangle
    // (`re`), whose dashes start at another corner: a dashed path that comes
    // back to its start stops 1/128 px short of it, so its dashes run on from
    // where it starts, as in the PNG.
    if (closed && dashed && i + 1 == s.points.size()) p -= (p - s.points[i - 1]).normalized() / 128.0;
    cairo_line_to(cr, p.x(), p.y());
  }
  cairo_set_line_width(cr, s.width_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, dashed ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  cairo_set_dash(cr, s.dash_px.data(), int(s.dash_px.size()), s.dash_offset_px);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  if (dashed && !closed && color.a >= 1) {
    for (const bool start : {true, false}) {
      if (!(start ? s.round_start : s.round_end)) continue;
      if (!dash_on_at(s.dash_px, start ? s.dash_offset_px : s.dash_offset_px + length)) continue;
      const Vec2& p = start ? s.points.front() : s.points.back();
      cairo_arc(cr, p.x(), p.y(), hw, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

void draw_piece(cairo_t* cr, const Piece& piece, const draw::Rgba& paper) {
  if (!piece.clip.empty()) {
    cairo_save(cr);
    for (const PixelSpan& span : piece.clip) cairo_rectangle(cr, span.x0, span.y, span.x1 - span.x0, span.rows);
    cairo_clip(cr);
  }
  set_color(cr, piece.color);
  if (const auto* s = std::get_if<StrokeRun>(&piece.shape)) {
    stroke_run(cr, *s, piece.color);
  } else if (const auto* t = std::get_if<Triangle>(&piece.shape)) {
    cairo_move_to(cr, t->a.x(), t->a.y());
    cairo_line_to(cr, t->b.x(), t->b.y());
    cairo_line_to(cr, t->c.x(), t->c.y());
    cairo_close_path(cr);
    cairo_fill(cr);
  } else if (const auto* d = std::get_if<Disc>(&piece.shape)) {
    cairo_arc(cr, d->center.x(), d->center.y(), d->radius_px, 0, 2 * M_PI);
    cairo_fill(cr);
    if (d->hole_px > 0) {
      cairo_set_source_rgba(cr, paper.r, paper.g, paper.b, paper.a);
      cairo_arc(cr, d->center.x(), d->center.y(), d->hole_px, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  if (!piece.clip.empty()) cairo_restore(cr);
}

// Whether two pieces are ink of one item seen alike: composited together.
bool same_faint_ink(const Piece& a, const Piece& b) {
  return a.ink == b.ink && a.pass == b.pass && a.color.r == b.color.r && a.color.g == b.color.g &&
         a.color.b == b.color.b && a.color.a == b.color.a;
}

// Whether a faint piece needs a group of its own: a dashed run, which may
// have a disc where a round end falls in a dash.
bool draws_several_shapes(const Piece& p) {
  if (const auto* s = std::get_if<StrokeRun>(&p.shape)) return !s->dash_px.empty() && (s->round_start || s->round_end);
  return false;
}

// Where a piece can put ink, image pixels, a pixel wider all round for the
// anti-aliasing: x0, y0, x1, y1.
std::array<double, 4> piece_box(const Piece& piece) {
  std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
  const auto add = [&](const Vec2& p, double r) {
    b = {std::min(b[0], p.x() - r), std::min(b[1], p.y() - r), std::max(b[2], p.x() + r), std::max(b[3], p.y() + r)};
  };
  if (const auto* s = std::get_if<StrokeRun>(&piece.shape)) {
    for (const Vec2& p : s->points) add(p, 0.5 * s->width_px + 1);
  } else if (const auto* t = std::get_if<Triangle>(&piece.shape)) {
    for (const Vec2& p : {t->a, t->b, t->c}) add(p, 1);
  } else if (const auto* d = std::get_if<Disc>(&piece.shape)) {
    add(d->center, d->radius_px + 1);
  }
  return b;
}

bool boxes_meet(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

// The pieces of pass `pass`, in their painter's order. An item drawn at an
// opacity below 1 (its own, or faded where hidden) is composited once, as
// one object at that opacity, as the PNG composites it: its pieces drawn
// opaque in a group (the union of shaft and head, of a path's runs, of a
// mesh outline's segments), laid down with the alpha where its first piece
// comes. So it is no darker where its parts overlap. A later piece joins the
// group only where no other ink drawn between them in painter's order can
// meet it (their boxes are apart): moving it earlier then changes nothing
// but the overlap with its own item. A group at an opacity
// is a PDF transparency group under a constant alpha, and in an SVG a <use>
// of the group through a mask of that alpha (an SVG 1.1 mask with a colour
// matrix filter, which rsvg and the browsers draw).
void draw_pass_pieces(cairo_t* cr, const std::vector<Piece>& pieces, int pass, const draw::Rgba& paper) {
  std::vector<bool> done(pieces.size(), false);
  for (size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    if (p.pass != pass || done[k]) continue;
    std::vector<size_t> group{k};
    if (p.color.a < 1) {
      std::vector<std::array<double, 4>> between;  // the boxes of the other pieces passed over
      for (size_t j = k + 1; j < pieces.size(); ++j) {
        if (done[j] || pieces[j].pass != pass) continue;
        const std::array<double, 4> box = piece_box(pieces[j]);
        const bool joins = same_faint_ink(p, pieces[j]) &&
                           std::none_of(between.begin(), between.end(), [&](const auto& b) { return boxes_meet(b, box); });
        if (joins) group.push_back(j);
        else between.push_back(box);
      }
    }
    if (group.size() == 1 && !(p.color.a < 1 && draws_several_shapes(p))) {
      draw_piece(cr, p, paper);
      continue;
    }
    cairo_push_group(cr);
    for (const size_t j : group) {
      Piece opaque = pieces[j];
      opaque.color.a = 1;
      draw_piece(cr, opaque, paper);
      done[j] = true;
    }
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, p.color.a);
  }
}

void outline_path(cairo_t* cr, const base::Outline& o, double dx, double dy) {
  cairo_new_path(cr);
  size_t k = 0;
  for (const base::Outline::Op op : o.ops) {
    switch (op) {
      case base::Outline::Op::move: cairo_move_to(cr, o.points[k][0] + dx, o.points[k][1] + dy); k += 1; break;
      case base::Outline::Op::line: cairo_line_to(cr, o.points[k][0] + dx, o.points[k][1] + dy); k += 1; break;
      case base::Outline::Op::cubic:
        cairo_curve_to(cr, o.points[k][0] + dx, o.points[k][1] + dy, o.points[k + 1][0] + dx, o.points[k + 1][1] + dy,
                       o.points[k + 2][0] + dx, o.points[k + 2][1] + dy);
        k += 3;
        break;
      case base::Outline::Op::close: cairo_close_path(cr); break;
    }
  }
}

// The label's glyphs as text in their fonts (label_fonts.h), each glyph where
// the typesetter set it, with the characters it stands for as its cluster so
// that the PDF's ToUnicode map (or the SVG's text) says what it reads; its
// rules as paths. Glyphs of one font and size go in one run.
void show_label_text(cairo_t* cr, const draw::Label& l, double x0, double y0) {
  const auto& glyphs = l.bitmap.glyphs;
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
  for (size_t start = 0; start < glyphs.size();) {
    size_t end = start + 1;
    while (end < glyphs.size() && glyphs[end].font_file == glyphs[start].font_file &&
           glyphs[end].face_index == glyphs[start].face_index && glyphs[end].size_px == glyphs[start].size_px) {
      ++end;
    }
    cairo_set_font_face(cr, label_font_face(glyphs[start].font_file, glyphs[start].face_index));
    cairo_set_font_size(cr, glyphs[start].size_px);
    std::vector<cairo_glyph_t> run;
    std::vector<cairo_text_cluster_t> clusters;
    std::string utf8;
    for (size_t k = start; k < end; ++k) {
      const draw::LabelGlyph& g = glyphs[k];
      run.push_back({g.glyph, x0 + g.x, y0 + g.y});
      clusters.push_back({int(g.text.size()), 1});
      utf8 += g.text;
    }
    cairo_show_text_glyphs(cr, utf8.data(), int(utf8.size()), run.data(), int(run.size()), clusters.data(),
                           int(clusters.size()), cairo_text_cluster_flags_t(0));
    start = end;
  }
  if (!l.bitmap.rules.empty()) {
    outline_path(cr, l.bitmap.rules, x0, y0);
    cairo_fill(cr);
  }
}

// A label as render/label_compositor.h sets it in the PNG: at the same
// whole-pixel origin, over a halo of the paper (draw/look.h: the halo width all
// round the glyphs), its glyphs filled in its colour — as outlines, or as text
// in the fonts (LabelGlyphs). On a see-through paper there is no halo: a PDF
// cannot knock out what lies under it, as the PNG's does, without turning the
// page into pixels.
// `under`: what the halo shows where it reaches a surface (the surfaces
// alone, halo_source); the paper without it.
void draw_label(cairo_t* cr, const draw::Label& l, const Vec2& origin, double px_per_pt, const draw::Rgba& paper,
                LabelGlyphs glyphs, cairo_pattern_t* under = nullptr) {
  const double x0 = std::round(origin.x()), y0 = std::round(origin.y());
  if (l.bitmap.outline.empty()) {
    // A label given as coverage alone (made by a program, not typeset): its
    // pixels, as a mask in its colour.
    const auto& b = l.bitmap;
    if (b.width <= 0 || b.height <= 0) return;
    SurfacePtr mask(cairo_image_surface_create(CAIRO_FORMAT_A8, b.width, b.height));
    check(cairo_surface_status(mask.get()), "label");
    cairo_surface_flush(mask.get());
    unsigned char* data = cairo_image_surface_get_data(mask.get());
    const int stride = cairo_image_surface_get_stride(mask.get());
    for (int y = 0; y < b.height; ++y) std::copy_n(&b.coverage[size_t(y) * size_t(b.width)], b.width, data + size_t(y) * size_t(stride));
    cairo_surface_mark_dirty(mask.get());
    set_color(cr, l.color);
    cairo_mask_surface(cr, mask.get(), x0, y0);
    return;
  }
  const double r = std::max(0.0, double(std::lround(l.halo_pt * px_per_pt)));
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  if (r > 0 && paper.a > 0) {
    // The halo: the glyphs' outline stroked 2r wide. It covers the glyphs'
    // strokes (never wider than 2r) and the paper around them; no group, so
    // every renderer lays it down alike.
    // Over a surface, the stroke is a mask through which the surfaces alone
    // are painted again (a soft mask: every PDF and SVG renderer has them,
    // where a pattern as a stroke's colour was drawn wrongly by one).
    if (under) {
      cairo_push_group(cr);
      // Two specks, all but clear, at the corners of the halo's box: an SVG
      // renderer takes a mask's filter region from its content's geometry, a
      // stroke's outline without its width, and would cut off the halo's rim.
      cairo_set_source_rgba(cr, 0, 0, 0, 1.0 / 256);
      for (const auto& [cx, cy] : {std::pair{x0 - r, y0 - r}, std::pair{x0 + l.bitmap.width + r, y0 + l.bitmap.height + r}}) {
        cairo_rectangle(cr, cx, cy, 1.0 / 64, 1.0 / 64);
      }
      cairo_fill(cr);
    }
    outline_path(cr, l.bitmap.outline, x0, y0);
    if (under) cairo_set_source_rgba(cr, 0, 0, 0, double(draw::look::kHaloOpacity));
    else cairo_set_source_rgba(cr, paper.r, paper.g, paper.b, double(draw::look::kHaloOpacity) * paper.a);
    cairo_set_line_width(cr, 2 * r);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
    if (under) {
      cairo_pattern_t* mask = cairo_pop_group(cr);
      cairo_set_source(cr, under);
      cairo_mask(cr, mask);
      cairo_pattern_destroy(mask);
    }
  }
  set_color(cr, l.color);
  if (glyphs == LabelGlyphs::text && !l.bitmap.glyphs.empty()) {
    show_label_text(cr, l, x0, y0);
    return;
  }
  outline_path(cr, l.bitmap.outline, x0, y0);
  cairo_fill(cr);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}


void paint_paper(cairo_t* cr, const draw::Rgba& paper) {
  if (paper.a <= 0) return;
  cairo_set_source_rgba(cr, paper.r, paper.g, paper.b, paper.a);
  cairo_paint(cr);
}

// The figure in the image's pixels: the opaque surfaces, the ink hidden by
// them and the ink behind glass, the translucent surfaces, the ink in front,
// the labels; each panel's ink and labels clipped to the panel.
void draw_fill(cairo_t* cr, const FlatFill& f) {
  if (!f.clip.empty()) {
    cairo_save(cr);
    cairo_new_path(cr);
    for (const PixelSpan& span : f.clip) cairo_rectangle(cr, span.x0, span.y, span.x1 - span.x0, span.rows);
    cairo_clip(cr);
  }
  // Every triangle counter-clockwise in one path, filled by the non-zero
  // rule: their union, with no seams where they meet.
  cairo_new_path(cr);
  for (const auto& t : f.triangles) {
    cairo_move_to(cr, t[0].x(), t[0].y());
    cairo_line_to(cr, t[1].x(), t[1].y());
    cairo_line_to(cr, t[2].x(), t[2].y());
    cairo_close_path(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  set_color(cr, f.color);
  cairo_fill(cr);
  if (!f.clip.empty()) cairo_restore(cr);
}

// How a page draws its labels: their glyphs as outlines or text, and whether
// the typeset ones are left to a LaTeX overlay (pdf_tex).
struct LabelDrawing {
  LabelGlyphs glyphs = LabelGlyphs::outlines;
  bool typeset_by_latex = false;
  std::vector<LabelWords>* words = nullptr;  // the text labels' words, in page points (an SVG's search layer)
  const render::PixelBox* page = nullptr;    // with `words`: the page's pixels
};

// A text label's words for the SVG's search layer: its glyphs' characters,
// its pen start on the baseline and its width, in the page's points.
LabelWords label_words(const draw::Label& l, double x0, double y0, const render::PixelBox& page, double px_per_pt) {
  LabelWords w;
  for (const draw::LabelGlyph& g : l.bitmap.glyphs) w.text += g.text;
  w.x = (x0 + l.bitmap.pen_x - page.x) / px_per_pt;
  w.baseline = (y0 + l.bitmap.baseline - page.y) / px_per_pt;
  w.width = l.bitmap.advance_px / px_per_pt;
  w.size = (l.bitmap.glyphs.empty() ? 0 : l.bitmap.glyphs.front().size_px) / px_per_pt;
  return w;
}

// Each panel's translucent layer `pass` and the flat fills that go with it
// (the forced fills after a panel's last layer, back to front), each cut
// at the outlines of the cone arrows in front of it (`arrows`).
void draw_layer_surfaces(cairo_t* cr, const draw::DrawList& list, const render::SurfaceLayers& layers,
                         const std::vector<std::vector<FlatFill>>& fills, int pass, ImageSources& images,
                         const std::vector<std::vector<ConeArrowShape>>& arrows) {
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const auto& d = layers.panels[i];
    const int count = int(d.layers.size());
    if (pass >= count) continue;
    paint_image(cr, d.layers[size_t(pass)], d.viewport.x, d.viewport.y, &images);
    if (i >= fills.size()) continue;
    clip_to(cr, d.viewport);
    const bool svg = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_SVG;
    const auto fill = [&](const FlatFill& f) {
      if (svg || f.beside_arrows.empty()) {
        draw_fill(cr, f);
        return;
      }
      FlatFill off = f;
      off.clip = f.clip_off_arrows;
      draw_fill(cr, off);
      // Beside the arrows it was cut at, up to their outlines.
      cairo_save(cr);
      cairo_new_path(cr);
      for (const PixelSpan& span : f.beside_arrows) cairo_rectangle(cr, span.x0, span.y, span.x1 - span.x0, span.rows);
      cairo_clip(cr);
      const render::PixelRect page{d.viewport.x, d.viewport.y, d.viewport.x + d.viewport.width, d.viewport.y + d.viewport.height};
      for (const size_t k : f.arrows) clip_outside_cone_arrow(cr, arrows.at(i).at(k), page);
      FlatFill beside = f;
      beside.clip.clear();
      draw_fill(cr, beside);
      cairo_restore(cr);
    };
    for (const FlatFill& f : fills[i]) {
      if (f.pass == pass) fill(f);
    }
    if (pass == count - 1) {
      std::vector<const FlatFill*> late;
      for (const FlatFill& f : fills[i]) {
        if (f.pass == kAfterLayers) late.push_back(&f);
      }
      std::stable_sort(late.begin(), late.end(), [](const FlatFill* a, const FlatFill* b) { return a->depth > b->depth; });
      for (const FlatFill* f : late) fill(*f);
    }
    cairo_reset_clip(cr);
  }
}

// What the labels' halos show (docs/decisions.md, "Halos knock out ink, not
// surfaces"): the figure's surfaces alone over the paper (the same images and
// fills the page drew, so the PDF holds each image once), painted through the
// halo at its opacity: a halo knocks out the ink under a label and leaves the
// surfaces as they are. Over paper alone it is the paper, and a halo that
// reaches no surface is stroked in the paper's colour as ever.
struct HaloSource {
  std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)> pattern{nullptr, cairo_pattern_destroy};
  std::vector<render::PixelRect> surfaces;  // where the surfaces are, image pixels
  bool reaches(const render::PixelRect& halo) const {
    return std::any_of(surfaces.begin(), surfaces.end(), [&](const render::PixelRect& s) { return s.overlaps(halo); });
  }
};

// The pixels of a premultiplied image that are not clear, offset by (x, y).
render::PixelRect covered_rect(const render::Image& image, int x, int y) {
  render::PixelRect r;
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i) {
      if (image.pixel(i, j)[3] != 0) r.add(render::PixelRect{x + i, y + j, x + i + 1, y + j + 1});
    }
  }
  return r;
}

HaloSource halo_source(cairo_t* cr, const draw::DrawList& list, const render::SurfaceLayers& layers,
                       const std::vector<std::vector<FlatFill>>& fills,
                       const std::vector<std::vector<ConeArrowShape>>& arrows, ImageSources& images) {
  HaloSource h;
  if (list.background.a <= 0) return h;  // no halo on a transparent paper
  bool labels = false;
  for (const draw::Panel& p : list.panels) labels = labels || !p.labels.empty();
  if (!labels) return h;
  h.surfaces.push_back(covered_rect(layers.opaque, 0, 0));
  int passes = 0;
  for (const auto& d : layers.panels) {
    passes = std::max(passes, int(d.layers.size()));
    for (const render::Image& layer : d.layers) h.surfaces.push_back(covered_rect(layer, d.viewport.x, d.viewport.y));
  }
  for (const auto& panel_fills : fills) {
    for (const FlatFill& f : panel_fills) {
      render::PixelRect r;
      for (const auto& t : f.triangles) {
        for (const Vec2& v : t) {
          const int x = int(std::floor(v.x())), y = int(std::floor(v.y()));
          r.add(render::PixelRect{x - 1, y - 1, x + 2, y + 2});
        }
      }
      h.surfaces.push_back(r);
    }
  }
  std::erase_if(h.surfaces, [](const render::PixelRect& r) { return r.empty(); });
  if (h.surfaces.empty()) return h;
  cairo_save(cr);
  cairo_reset_clip(cr);
  cairo_push_group(cr);
  paint_paper(cr, list.background);
  paint_image(cr, layers.opaque, 0, 0, &images);
  for (int pass = 0; pass < passes; ++pass) draw_layer_surfaces(cr, list, layers, fills, pass, images, arrows);
  h.pattern.reset(cairo_pop_group(cr));
  cairo_restore(cr);
  return h;
}

void draw_figure(cairo_t* cr, const draw::DrawList& list, const VectorPlan& plan, std::vector<std::string>* warnings,
                 const LabelDrawing& labels) {
  const render::SurfaceLayers& layers = plan.layers;
  const auto& pieces = plan.pieces;
  const auto& fills = plan.fills;
  const double px_per_pt = draw::points_to_pixels(1.0, list.dpi);
  const draw::Rgba& paper = list.background;
  // The opaque surfaces and the cone arrows among them; then, pass by pass,
  // each panel's ink of the pass and its translucent layer of that number;
  // the ink in front comes last.
  ImageSources images;
  paint_image(cr, layers.opaque, 0, 0, &images);
  for (size_t i = 0; i < plan.cone_arrows.size(); ++i) {
    clip_to(cr, list.panels[i].viewport);
    draw_cone_arrows(cr, plan.cone_arrows[i]);
  }
  cairo_reset_clip(cr);
  int passes = 0;
  for (const auto& d : layers.panels) passes = std::max(passes, int(d.layers.size()));
  for (int pass = -1; pass <= passes; ++pass) {
    for (size_t i = 0; i < list.panels.size(); ++i) {
      clip_to(cr, list.panels[i].viewport);
      draw_pass_pieces(cr, pieces[i], pass, paper);
    }
    cairo_reset_clip(cr);
    if (pass < 0) continue;
    draw_layer_surfaces(cr, list, layers, fills, pass, images, plan.cone_arrows);
  }
  const HaloSource halo = halo_source(cr, list, layers, fills, plan.cone_arrows, images);
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    clip_to(cr, panel.viewport);
    const draw::ViewTransform& view = layers.panels.at(i).view;
    for (const draw::Label& l : panel.labels) {
      const Vec2 a = draw::label_anchor_px(l, view);
      const Vec2 o = draw::label_origin(l, a, px_per_pt);
      if (warnings && !render::label_fits(panel.viewport, list.width_px, list.height_px, l, o)) {
        warnings->push_back(render::clipped_label_warning(l));
      }
      if (labels.typeset_by_latex && label_set_by_latex(l)) continue;
      draw_label(cr, l, o, px_per_pt, paper, labels.glyphs,
                 halo.reaches(render::label_halo_rect(l, a, px_per_pt)) ? halo.pattern.get() : nullptr);
      if (labels.words && labels.glyphs == LabelGlyphs::text && !l.bitmap.glyphs.empty()) {
        labels.words->push_back(label_words(l, std::round(o.x()), std::round(o.y()), *labels.page, px_per_pt));
      }
    }
  }
  cairo_reset_clip(cr);
  check(cairo_status(cr), "drawing");
}

}  // namespace

std::optional<std::string> check_vector_limits(const draw::DrawList& list) {
  const std::int64_t pixels = std::int64_t(list.width_px) * list.height_px;
  if (pixels <= base::kMaxVectorPixels) return std::nullopt;
  return "a PDF or SVG of " + std::to_string(list.width_px) + "x" + std::to_string(list.height_px) +
         " px is over the limit of " + std::to_string(base::kMaxVectorPixels) +
         " pixels (4096x4096) for vector output, whose surfaces are full-size images: lower the size or the dpi, "
         "or write a PNG";
}

VectorPlan plan_vector_figure(const draw::SeenFigure& figure, render::Renderer& renderer,
                              std::optional<render::PixelBox> page) {
  if (auto why = check_vector_limits(figure.list)) throw std::runtime_error(*why);
  using Clock = std::chrono::steady_clock;
  auto t = Clock::now();
  VectorPlan plan;
  const auto mark = [&](const char* phase) {
    const auto now = Clock::now();
    plan.timings.push_back({phase, std::chrono::duration<double, std::milli>(now - t).count()});
    t = now;
  };
  const draw::DrawList& list = figure.list;
  // The crop box is the PNG's, found where the figure is not paper: from the
  // raster pass when the caller ran one, else from one run here.
  if (!page) page = list.crop_margin_px ? renderer.render(figure).crop : render::PixelBox{0, 0, list.width_px, list.height_px};
  plan.page = *page;
  plan.fills = plan_flat_fills(figure);
  const bool any = std::any_of(plan.fills.begin(), plan.fills.end(), [](const auto& f) { return !f.empty(); });
  const bool cone_shapes = cone_arrows_as_shapes(figure);
  if (cone_shapes) plan.cone_arrows = plan_cone_arrows(figure);
  mark("plan");
  plan.layers = renderer.render_surface_layers(any ? without_fill_colours(figure, plan.fills) : figure, cone_shapes);
  mark("surfaces");
  place_flat_fills(plan.fills, plan.layers);
  if (cone_shapes) {
    clip_cone_arrows(plan.cone_arrows, figure, plan.layers);
    cut_fills_at_cone_arrows(plan.cone_arrows, plan.fills, figure, plan.layers);
  }
  const double px_per_pt = figure.px_per_pt();
  plan.pieces.resize(list.panels.size());
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    plan.pieces[i] = ink_pieces(panel, figure.views[i], DepthOracle(plan.layers.panels.at(i)), px_per_pt);
  }
  mark("ink runs");
  return plan;
}

namespace {

// The page's size in points: the plan's pixels at the figure's dpi.
std::pair<double, double> page_points(const draw::SeenFigure& figure, const VectorPlan& plan) {
  const double px_per_pt = figure.px_per_pt();
  return {plan.page.width / px_per_pt, plan.page.height / px_per_pt};
}

// Identical bytes for identical figures: a fixed creator and date; and the
// alt text where a PDF reader and LaTeX's tagging look for a document's words
// (Cairo 1.16 writes no /Alt on a figure's structure element, so Title and
// Subject carry it).
void set_pdf_metadata(cairo_surface_t* surface, const draw::DrawList& list) {
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "geofig");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
  if (!list.alt_title.empty()) cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, list.alt_title.c_str());
  if (!list.alt_description.empty()) {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, list.alt_description.c_str());
  }
}

// One page of the figure on `surface`: the paper, then the figure in the image's pixels at the page's scale.
void draw_page(cairo_surface_t* surface, const draw::SeenFigure& figure, const VectorPlan& plan,
               std::vector<std::string>* warnings, bool show_page, const LabelDrawing& labels) {
  ContextPtr pc(cairo_create(surface));
  cairo_t* c = pc.get();
  const double px_per_pt = figure.px_per_pt();
  paint_paper(c, figure.list.background);
  cairo_scale(c, 1.0 / px_per_pt, 1.0 / px_per_pt);
  cairo_translate(c, -plan.page.x, -plan.page.y);
  draw_figure(c, figure.list, plan, warnings, labels);
  if (show_page) cairo_show_page(c);
}

}  // namespace

VectorResult write_vector_figure(const draw::SeenFigure& figure, const VectorPlan& plan, Format format,
                                 const VectorOptions& options) {
  const draw::DrawList& list = figure.list;
  VectorResult result;
  result.width_px = plan.page.width;
  result.height_px = plan.page.height;
  const auto [width_pt, height_pt] = page_points(figure, plan);
  const bool pdf = format != Format::svg;
  SurfacePtr surface(pdf ? cairo_pdf_surface_create_for_stream(append_bytes, &result.bytes, width_pt, height_pt)
                         : cairo_svg_surface_create_for_stream(append_bytes, &result.bytes, width_pt, height_pt));
  check(cairo_surface_status(surface.get()), "page");
  if (pdf) {
    set_pdf_metadata(surface.get(), list);
  } else {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  }
  std::vector<LabelWords> words;
  draw_page(surface.get(), figure, plan, &result.warnings, false,
            {options.glyphs, format == Format::pdf_tex, format == Format::svg ? &words : nullptr, &plan.page});
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "writing");
  if (format == Format::svg) {
    result.bytes = with_svg_alt(with_svg_label_words(renumber_svg_ids(result.bytes), words), list.alt_title,
                                list.alt_description);
  }
  if (format == Format::pdf_tex) result.latex_overlay = latex_overlay(list, plan.layers, plan.page, options.pdf_name);
  return result;
}

struct PdfPages::State {
  std::vector<uint8_t> bytes;
  SurfacePtr surface;
  int pages = 0;
};

PdfPages::PdfPages() : state_(std::make_unique<State>()) {}
PdfPages::~PdfPages() = default;

std::vector<std::string> PdfPages::add(const draw::SeenFigure& figure, render::Renderer& renderer,
                                       std::optional<render::PixelBox> page, LabelGlyphs glyphs) {
  const VectorPlan plan = plan_vector_figure(figure, renderer, page);
  const auto [width_pt, height_pt] = page_points(figure, plan);
  State& s = *state_;
  if (!s.surface) {
    s.surface.reset(cairo_pdf_surface_create_for_stream(append_bytes, &s.bytes, width_pt, height_pt));
    check(cairo_surface_status(s.surface.get()), "page");
    set_pdf_metadata(s.surface.get(), figure.list);
  } else {
    cairo_pdf_surface_set_size(s.surface.get(), width_pt, height_pt);  // before anything is drawn on the page
  }
  std::vector<std::string> warnings;
  draw_page(s.surface.get(), figure, plan, &warnings, true, {glyphs, false});
  check(cairo_surface_status(s.surface.get()), "page");
  ++s.pages;
  return warnings;
}

int PdfPages::pages() const { return state_->pages; }

std::vector<uint8_t> PdfPages::finish() {
  State& s = *state_;
  if (!s.surface) throw std::runtime_error("a PDF of no pages");
  cairo_surface_finish(s.surface.get());
  check(cairo_surface_status(s.surface.get()), "writing");
  s.surface.reset();
  return std::move(s.bytes);
}

std::vector<VectorResult> render_vector_figures(const draw::SeenFigure& figure, render::Renderer& renderer,
                                                const std::vector<Format>& formats,
                                                std::optional<render::PixelBox> page, const VectorOptions& options) {
  std::vector<VectorResult> out;
  if (formats.empty()) return out;
  const VectorPlan plan = plan_vector_figure(figure, renderer, page);
  for (const Format f : formats) {
    const auto t = std::chrono::steady_clock::now();
    out.push_back(write_vector_figure(figure, plan, f, options));
    out.back().timings = plan.timings;
    out.back().timings.push_back(
        {"page", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count()});
  }
  return out;
}

VectorResult render_vector_figure(const draw::SeenFigure& figure, render::Renderer& renderer, Format format,
                                  const VectorOptions& options) {
  return std::move(render_vector_figures(figure, renderer, {format}, std::nullopt, options).front());
}

VectorResult render_vector_figure(const draw::DrawList& list, render::Renderer& renderer, Format format,
                                  const VectorOptions& options) {
  return render_vector_figure(draw::see_figure(list), renderer, format, options);
}

}  // namespace geofig::vector

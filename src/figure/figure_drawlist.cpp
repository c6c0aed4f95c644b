#include "figure/figure_drawlist.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "base/limits.h"
#include "draw/camera_fit_loop.h"
#include "figure/mesh_file.h"
#include "figure/theme.h"
#include "figure/typeset_label.h"
#include "geometry/circle_arc.h"
#include "scene/alt_text.h"

namespace geofig::figure {

using namespace geofig::draw;  // this module builds DrawLists: their types unqualified

namespace {

Rgba rgba(const scene::Color& c) { return Rgba{c.r, c.g, c.b, c.a}; }

HiddenStyle hidden(scene::HiddenStyle h) {
  switch (h) {
    case scene::HiddenStyle::hide: return HiddenStyle::hide;
    case scene::HiddenStyle::dashed: return HiddenStyle::dashed;
    case scene::HiddenStyle::faded: return HiddenStyle::faded;
    case scene::HiddenStyle::on_top: return HiddenStyle::on_top;
  }
  return HiddenStyle::dashed;
}

Anchor anchor(scene::Placement p) {
  switch (p) {
    case scene::Placement::automatic: return Anchor::above_right;
    case scene::Placement::center: return Anchor::center;
    case scene::Placement::above: return Anchor::above;
    case scene::Placement::below: return Anchor::below;
    case scene::Placement::left: return Anchor::left;
    case scene::Placement::right: return Anchor::right;
    case scene::Placement::above_left: return Anchor::above_left;
    case scene::Placement::above_right: return Anchor::above_right;
    case scene::Placement::below_left: return Anchor::below_left;
    case scene::Placement::below_right: return Anchor::below_right;
  }
  return Anchor::above_right;
}

// The figure style's macros; the loader checked them, so a failure here is a bug.
typeset::Macros style_macros(const scene::Figure& f) {
  auto m = typeset::Macros::define(f.style.macros);
  if (auto* e = std::get_if<typeset::ParseError>(&m)) throw std::logic_error("the style's macros, checked when read: " + e->message);
  return std::get<typeset::Macros>(std::move(m));
}

class Builder {
 public:
  Builder(const scene::Figure& f, const typeset::Typesetter& t, std::map<int, std::string>& names,
          std::map<int, std::string>& at, std::map<int, std::string>& label_items)
      : f_(f), t_(t), names_(names), at_(at), label_items_(label_items), macros_(style_macros(f)) {}

  // A fresh object id, named for reports: a key that survives edits of the
  // scene elsewhere (the item's kind and its ordinal among items of that
  // kind, or a label's text), then where the item stands in the file.
  // A mark of a named object is keyed by that name ("beta_star.b2").
  template <class Mark>
  int id(const Mark& m) const {
    const std::string& source = m.source;
    const std::string kind = source.substr(0, source.find(' '));
    std::string key;
    if (m.name.empty()) {
      key = kind + " #" + std::to_string(++ordinal_[kind]);
    } else {
      const int n = ++ordinal_["named " + m.name];
      key = m.name + (n > 1 ? " #" + std::to_string(n) : "");
    }
    names_[++id_] = key + " (" + source + ")";
    if (const auto p = source.find(" at "); p != std::string::npos) at_[id_] = source.substr(p + 4);
    return id_;
  }
  int label_id(const std::string& text, const scene::Position& at) const {
    const int n = ++ordinal_["label " + text];
    names_[++id_] = "label " + text + (n > 1 ? " #" + std::to_string(n) : "");
    if (at.line > 0) at_[id_] = at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
    return id_;
  }

  Label label(const scene::LabelSpec& spec, const Vec3& at, const scene::Color& color) const {
    return label(spec, at, color, spec.text);
  }
  // The label of the item `source` names ("vector at file:line:col"): lint
  // lets a label's halo cover its own item's ink.
  Label label_of(const std::string& source, const scene::LabelSpec& spec, const Vec3& at, const scene::Color& color) const {
    Label l = label(spec, at, color);
    if (const auto p = source.find(" at "); p != std::string::npos) label_items_[l.object_id] = source.substr(p + 4);
    return l;
  }
  // The label named and reported by its text as written, set as `tex`.
  Label label(const scene::LabelSpec& spec, const Vec3& at, const scene::Color& color, const std::string& tex) const {
    auto r = typeset_label(t_, tex, spec.size_pt.value_or(f_.style.label_pt), f_.dpi, &macros_,
                           f_.style.font ? &*f_.style.font : nullptr);
    if (auto* e = std::get_if<typeset::TypesetError>(&r)) {
      scene::Position p = spec.at;
      if (p.line > 0) p.column += e->column - 1;
      throw scene::SceneError(p, "label " + base::quoted(spec.text) + ": " + e->message);
    }
    Label l;
    l.text = spec.text;
    l.anchor = at;
    l.placement = anchor(spec.placement);
    l.offset_pt = spec.placement == scene::Placement::center ? 0.0f : 2.5f;
    l.bitmap = std::get<LabelBitmap>(std::move(r));
    l.color = Rgba{color.r, color.g, color.b, color.a};  // a faded item's labels fade with it
    l.halo_pt = float(f_.style.halo_pt);
    l.object_id = label_id(spec.text, spec.at);
    l.movable = spec.placement != scene::Placement::center;  // a side is a preference (draw/label_placement.h)
    return l;
  }

  Panel panel(const scene::PanelSpec& s, const Viewport& vp) const {
    Panel p;
    p.viewport = vp;
    const scene::CameraSpec& c = s.camera;
    p.camera.projection = c.projection == scene::ProjectionKind::perspective ? Projection::perspective : Projection::orthographic;
    p.camera.eye = c.eye;
    p.camera.target = c.target;
    p.camera.up = c.up;
    p.camera.fov_y_deg = c.fov_deg;
    p.camera.ortho_height = c.height;
    for (const auto& m : s.surfaces) {
      Surface surface;
      switch (m.shape) {
        case scene::Shape::parallelogram: surface.shape = SurfaceShape::parallelogram; break;
        case scene::Shape::sphere: surface.shape = SurfaceShape::sphere; break;
        case scene::Shape::hemisphere: surface.shape = SurfaceShape::hemisphere; break;  // on the axis's side
        case scene::Shape::disc: surface.shape = SurfaceShape::disc; break;
        case scene::Shape::cylinder_band: surface.shape = SurfaceShape::cylinder_band; break;
        case scene::Shape::cone: surface.shape = SurfaceShape::cone; break;  // apex at the centre
      }
      surface.origin = m.origin;
      surface.u = m.u;
      surface.v = m.v;
      surface.center = m.center;
      surface.axis = m.axis;
      surface.radius = m.radius;
      surface.z0 = m.z0;
      surface.z1 = m.z1;
      surface.color = rgba(m.color);
      surface.shading = m.lit ? Shading::lit : Shading::unlit;
      surface.outline = m.outline;
      surface.outline_hidden = hidden(m.outline_hidden);
      surface.outline_color = Rgba{0.25f, 0.25f, 0.25f, 1};
      surface.outline_width_pt = 0.5f;
      surface.object_id = id(m);
      p.surfaces.push_back(std::move(surface));
    }
    for (const auto& m : s.meshes) {
      Mesh mesh;
      try {
        mesh = load_mesh_file(m.file);
      } catch (const std::runtime_error& e) {
        throw scene::SceneError(m.at, e.what());
      }
      for (auto& q : mesh.positions) q = m.R * (m.scale * q) + m.t;
      for (auto& n : mesh.normals) n = m.R * n;
      mesh.color = rgba(m.color);
      mesh.outline = m.outline;
      mesh.outline_width_pt = 0.5f;
      mesh.object_id = id(m);
      p.meshes.push_back(std::move(mesh));
    }
    for (const auto& l : s.lines) {
      StrokeStyle look;
      look.width_pt = l.width_pt;
      look.color = rgba(l.color);
      look.dash = l.dash;
      look.hidden = hidden(l.hidden);
      look.hidden_behind_translucent = l.hidden_behind_translucent;
      look.object_id = id(l);
      Vec3 middle = Vec3::Zero();
      const CurveHead head{l.head, float(f_.style.head_length_pt), float(f_.style.head_width_pt), l.heads};
      if (l.arc) {
        const geometry::CircleArc& circle = l.arc->arc;
        Arc arc;
        static_cast<StrokeStyle&>(arc) = look;
        arc.center = circle.center;
        arc.axis = circle.axis;
        arc.from = circle.from;
        arc.radius = circle.radius;
        arc.angle = circle.angle;
        arc.segments = l.arc->segments;
        arc.head = head;
        p.arcs.push_back(std::move(arc));
        middle = geometry::point_on(circle, 0.5 * circle.angle);
      } else {
        Polyline pl;
        static_cast<StrokeStyle&>(pl) = look;
        pl.points = l.points;
        pl.closed = l.closed;
        pl.head = head;
        pl.whole = l.whole;
        p.polylines.push_back(std::move(pl));
        if (l.points.empty()) continue;
        middle = l.points.size() == 2 ? Vec3(0.5 * (l.points[0] + l.points[1])) : l.points[l.points.size() / 2];
      }
      if (l.label) p.labels.push_back(label_of(l.source, *l.label, l.label_anchor.value_or(middle), l.color));
    }
    // A label at an arrow's tip goes beyond it, on the side the arrow points to on screen.
    auto beyond = [&](const Vec3& from, const Vec3& to) {
      const Vec2 a = pixel_of(p.camera, vp, from), b = pixel_of(p.camera, vp, to);
      const double dx = b.x() - a.x(), dy = b.y() - a.y();
      if (std::hypot(dx, dy) < 1e-6) return Anchor::above_right;
      const double angle = std::atan2(-dy, dx);  // screen y is down
      const int sector = int(std::lround(angle / (std::numbers::pi / 4))) & 7;
      const Anchor by_sector[8] = {Anchor::right, Anchor::above_right, Anchor::above, Anchor::above_left,
                                   Anchor::left, Anchor::below_left, Anchor::below, Anchor::below_right};
      return by_sector[sector];
    };
    for (const auto& a : s.arrows) {
      Arrow ar;
      ar.from = a.from;
      ar.to = a.to;
      ar.head = a.cone ? ArrowHead::cone : ArrowHead::flat;
      ar.shaft_width_pt = a.cone ? 2.6f * a.width_pt : a.width_pt;
      ar.head_length_pt = float(f_.style.head_length_pt) * (a.cone ? 1.3f : 1.0f);
      ar.head_width_pt = float(f_.style.head_width_pt) * (a.cone ? 1.4f : 1.0f);
      ar.color = rgba(a.color);
      ar.dash = a.dash;
      ar.hidden = hidden(a.hidden);
      ar.hidden_behind_translucent = a.hidden_behind_translucent;
      ar.object_id = id(a);
      p.arrows.push_back(ar);
      if (a.label) {
        Label l = label_of(a.source, *a.label, a.label_anchor.value_or(a.to), a.color);
        if (a.label->placement == scene::Placement::automatic && !a.label_anchor) {
          l.placement = beyond(a.from, a.to);
          l.offset_pt = 3.5f;
        }
        p.labels.push_back(std::move(l));
      }
    }
    for (const auto& q : s.points) {
      Point pt;
      pt.position = q.at;
      pt.radius_pt = q.radius_pt;
      pt.color = rgba(q.color);
      pt.hollow = q.hollow;
      pt.hidden = hidden(q.hidden);
      pt.hidden_behind_translucent = q.hidden_behind_translucent;
      pt.object_id = id(q);
      p.points.push_back(pt);
      if (q.label) p.labels.push_back(label_of(q.source, *q.label, q.at, q.color));
    }
    for (const auto& t : s.texts) p.labels.push_back(label_of(t.source, t.label, t.at, t.color));
    if (!s.tag.empty()) {
      scene::LabelSpec tag;
      // Text, upright as the notes' tags, not math italic (math inside $…$).
      tag.text = s.tag;
      tag.placement = scene::Placement::below_right;
      const std::string upright = s.tag.find('$') == std::string::npos ? "\\text{" + s.tag + "}" : s.tag;
      Label l = label(tag, Vec3(vp.x + 12, vp.y + 10, 0), scene::Color{0, 0, 0, 1}, upright);
      l.in_pixels = true;
      l.offset_pt = 0;
      l.movable = false;  // the panel's tag stays in its corner
      p.labels.push_back(l);
    }
    return p;
  }

 private:
  const scene::Figure& f_;
  const typeset::Typesetter& t_;
  std::map<int, std::string>& names_;
  std::map<int, std::string>& at_;
  std::map<int, std::string>& label_items_;
  const typeset::Macros macros_;
  mutable std::map<std::string, int> ordinal_;
  mutable int id_ = 0;
};

}  // namespace

namespace {
// The figure's DrawList, its panels as the scene gives their cameras (not yet fitted).
DrawList unfitted_drawlist(const scene::Figure& f, const typeset::Typesetter& t) {
  DrawList list;
  list.width_px = f.width_px;
  list.height_px = f.height_px;
  list.dpi = f.dpi;
  list.background = rgba(f.background);
  list.crop_margin_px = f.crop_margin_px;
  list.crop_keeps_width = f.height_from_content;
  list.alt_description = scene::alt_description(f);
  list.alt_title = f.alt.empty() ? list.alt_description : f.alt;
  switch (f.vector_surfaces) {
    case scene::VectorSurfaces::automatic: list.vector_surfaces = VectorSurfaces::automatic; break;
    case scene::VectorSurfaces::images: list.vector_surfaces = VectorSurfaces::images; break;
    case scene::VectorSurfaces::fills: list.vector_surfaces = VectorSurfaces::fills; break;
  }
  const int n = int(f.panels.size());
  std::vector<double> widths;
  for (const auto& p : f.panels) widths.push_back(p.width);
  const auto vps = panel_grid(f.width_px, f.height_px, n, f.columns > 0 ? f.columns : n, widths);
  Builder b(f, t, list.object_names, list.object_at, list.label_items);
  for (size_t i = 0; i < f.panels.size(); ++i) list.panels.push_back(b.panel(f.panels[i], vps[i]));
  apply_theme(f.style.theme, list);
  return list;
}

// The steps seen together: panels asked to fit their content are fitted over
// what every step draws (the steps share the scene's panels and cameras), with
// their labels where placement puts them (draw/camera_fit_loop.h); where that
// cannot be done (nothing drawn, or all at one point) the view stays as given.
std::vector<draw::SeenFigure> see_steps(const std::vector<const scene::Figure*>& steps, const typeset::Typesetter& t) {
  std::vector<DrawList> lists;
  for (const scene::Figure* f : steps) lists.push_back(unfitted_drawlist(*f, t));
  std::vector<std::optional<PanelFit>> fits;
  if (!steps.empty()) {
    const scene::Figure& first = *steps.front();
    const size_t columns = first.columns > 0 ? size_t(first.columns) : std::max<size_t>(1, first.panels.size());
    for (size_t i = 0; i < first.panels.size(); ++i) {
      const scene::CameraSpec& c = first.panels[i].camera;
      if (!c.fit_margin_px) {
        fits.emplace_back();
        continue;
      }
      const FitShare share = c.fit_share == scene::FitShare::row      ? FitShare::row
                             : c.fit_share == scene::FitShare::figure ? FitShare::figure
                                                                      : FitShare::none;
      fits.push_back(PanelFit{*c.fit_margin_px, share, int(i / columns)});
    }
  }
  return fit_and_place(std::move(lists), fits);
}
}  // namespace

std::vector<draw::SeenFigure> see_scene_steps(const std::vector<scene::Figure>& steps, const typeset::Typesetter& t) {
  std::vector<const scene::Figure*> figures;
  for (const scene::Figure& f : steps) figures.push_back(&f);
  return see_steps(figures, t);
}

draw::SeenFigure see_scene_figure(const scene::Figure& f, const typeset::Typesetter& t) {
  return std::move(see_steps({&f}, t).front());
}

DrawList figure_to_drawlist(const scene::Figure& f, const typeset::Typesetter& t) {
  return see_scene_figure(f, t).list;
}

}  // namespace geofig::figure

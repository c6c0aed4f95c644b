#include "draw/dump.h"

#include <cstdio>
#include <string>

#include "base/digest.h"

namespace geofig::draw {

namespace {

class Writer {
 public:
  Writer& raw(const std::string& s) { out_ += s; return *this; }
  Writer& num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v == 0.0 ? 0.0 : v);  // no "-0"
    out_ += b;
    return *this;
  }
  Writer& vec(const Vec3& v) { return raw("(").num(v.x()).raw(", ").num(v.y()).raw(", ").num(v.z()).raw(")"); }
  Writer& color(const Rgba& c) {
    return raw("rgba(").num(c.r).raw(", ").num(c.g).raw(", ").num(c.b).raw(", ").num(c.a).raw(")");
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

const char* name(HiddenStyle h) {
  switch (h) {
    case HiddenStyle::hide: return "hide";
    case HiddenStyle::dashed: return "dashed";
    case HiddenStyle::faded: return "faded";
    case HiddenStyle::on_top: return "on_top";
  }
  return "?";
}
const char* name(SurfaceShape s) {
  switch (s) {
    case SurfaceShape::parallelogram: return "parallelogram";
    case SurfaceShape::sphere: return "sphere";
    case SurfaceShape::hemisphere: return "hemisphere";
    case SurfaceShape::disc: return "disc";
    case SurfaceShape::cylinder_band: return "cylinder_band";
    case SurfaceShape::cone: return "cone";
  }
  return "?";
}

const char* name(Shading s) {
  switch (s) {
    case Shading::unlit: return "unlit";
    case Shading::flat: return "flat";
    case Shading::lit: return "lit";
  }
  return "?";
}

}  // namespace

std::string dump(const DrawList& list) {
  Writer w;
  w.raw("figure ").num(list.width_px).raw("x").num(list.height_px).raw(" dpi ").num(list.dpi)
      .raw(" background ").color(list.background).raw("\n");
  for (size_t pi = 0; pi < list.panels.size(); ++pi) {
    const Panel& p = list.panels[pi];
    const Camera& c = p.camera;
    w.raw("panel ").num(double(pi)).raw(" viewport ").num(p.viewport.x).raw(" ").num(p.viewport.y).raw(" ")
        .num(p.viewport.width).raw(" ").num(p.viewport.height).raw("\n");
    w.raw("  camera ").raw(c.projection == Projection::perspective ? "perspective" : "orthographic")
        .raw(" eye ").vec(c.eye).raw(" target ").vec(c.target).raw(" up ").vec(c.up);
    if (c.projection == Projection::perspective) w.raw(" fov_y ").num(c.fov_y_deg);
    else w.raw(" height ").num(c.ortho_height);
    w.raw("\n");
    for (const Surface& m : p.surfaces) {
      w.raw("  surface #").num(m.object_id).raw(" ").raw(name(m.shape));
      if (m.shape == SurfaceShape::parallelogram) {
        w.raw(" origin ").vec(m.origin).raw(" u ").vec(m.u).raw(" v ").vec(m.v);
      } else {
        w.raw(" center ").vec(m.center).raw(" axis ").vec(m.axis).raw(" r ").num(m.radius);
        if (m.shape == SurfaceShape::cylinder_band) w.raw(" z ").num(m.z0).raw(" ").num(m.z1);
        if (m.shape == SurfaceShape::cone) w.raw(" height ").num(m.z1);
      }
      w.raw(" ").color(m.color).raw(" ").raw(name(m.shading)).raw(m.outline ? " outline" : "").raw("\n");
    }
    for (const Mesh& m : p.meshes) {
      w.raw("  mesh #").num(m.object_id).raw(" vertices ").num(double(m.positions.size())).raw(" triangles ")
          .num(double(m.indices.size() / 3)).raw(" ").color(m.color).raw(" ").raw(name(m.shading))
          .raw(m.outline ? " outline" : "").raw("\n");
    }
    auto heads_at = [&](const CurveHead& h) {
      if (h.at_fractions.empty()) return;
      w.raw(" heads at");
      for (double f : h.at_fractions) w.raw(" ").num(f);
    };
    for (const Polyline& l : p.polylines) {
      w.raw("  polyline #").num(l.object_id).raw(l.closed ? " closed" : "").raw(l.head.at_end ? " head" : "").raw(" width ").num(l.width_pt)
          .raw("pt ").color(l.color).raw(" hidden ").raw(name(l.hidden));
      if (!l.dash.empty()) {
        w.raw(" dash");
        for (float d : l.dash) w.raw(" ").num(d);
      }
      heads_at(l.head);
      w.raw("\n   ");
      for (const Vec3& q : l.points) w.raw(" ").vec(q);
      w.raw("\n");
    }
    for (const Arc& a : p.arcs) {
      w.raw("  arc #").num(a.object_id).raw(" center ").vec(a.center).raw(" axis ").vec(a.axis).raw(" from ")
          .vec(a.from).raw(" r ").num(a.radius).raw(" angle ").num(a.angle).raw(" width ").num(a.width_pt)
          .raw("pt ").color(a.color).raw(" hidden ").raw(name(a.hidden));
      if (a.segments > 0) w.raw(" segments ").num(a.segments);
      if (a.head.at_end) w.raw(" head");
      heads_at(a.head);
      w.raw("\n");
    }
    for (const Arrow& a : p.arrows) {
      w.raw("  arrow #").num(a.object_id).raw(a.head == ArrowHead::flat ? " flat " : " cone ").vec(a.from)
          .raw(" -> ").vec(a.to).raw(" shaft ").num(a.shaft_width_pt).raw(" head ").num(a.head_length_pt)
          .raw("x").num(a.head_width_pt).raw(a.world_units ? " world" : "pt").raw(" ").color(a.color)
          .raw(" hidden ").raw(name(a.hidden)).raw("\n");
    }
    for (const Point& q : p.points) {
      w.raw("  point #").num(q.object_id).raw(" ").vec(q.position).raw(" r ").num(q.radius_pt).raw("pt ")
          .color(q.color).raw(q.hollow ? " hollow" : "").raw(" hidden ").raw(name(q.hidden)).raw("\n");
    }
    for (const Label& l : p.labels) {
      const std::string hash = base::Digest().add(l.bitmap.coverage.data(), l.bitmap.coverage.size()).hex();
      w.raw("  label #").num(l.object_id).raw(" \"").raw(l.text).raw("\" at ").vec(l.anchor)
          .raw(l.in_pixels ? " px" : "").raw(" offset ").num(l.offset_pt).raw("pt bitmap ").num(l.bitmap.width)
          .raw("x").num(l.bitmap.height).raw(" baseline ").num(l.bitmap.baseline).raw(" hash ").raw(hash).raw("\n");
    }
  }
  return w.take();
}

}  // namespace geofig::draw

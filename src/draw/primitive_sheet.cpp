#include "draw/primitive_sheet.h"

#include <cmath>
#include <numbers>

#include "draw/tessellate.h"
#include "draw/test_bitmap.h"

namespace geofig::draw {

namespace {
constexpr double kPi = std::numbers::pi;
const Rgba kBlue{0.12f, 0.37f, 0.75f, 1};
const Rgba kRed{0.84f, 0.25f, 0.17f, 1};
const Rgba kGreen{0.17f, 0.63f, 0.17f, 1};

Label tag(const char* text, int x, int y, double dpi) {
  Label l;
  l.text = text;
  l.anchor = Vec3(x, y, 0);
  l.in_pixels = true;
  l.placement = Anchor::below_right;
  l.offset_pt = 0;
  l.bitmap = test_label_bitmap(text, int(points_to_pixels(kPrimitiveSheetLabelPt, dpi)));
  return l;
}

// (a) 2D line art with an orthographic camera looking down -z.
Panel line_art(const Viewport& vp, double dpi) {
  Panel p;
  p.viewport = vp;
  p.camera.projection = Projection::orthographic;
  p.camera.eye = Vec3(0, 0, 10);
  p.camera.target = Vec3(0, 0, 0);
  p.camera.up = Vec3(0, 1, 0);
  p.camera.ortho_height = 8.6;
  int id = 1;
  // A fan of 0.5 pt lines at many angles: no staircase on any of them.
  for (int i = 0; i < 12; ++i) {
    const double a = kPi / 2 * i / 11;
    Polyline l;
    l.points = {Vec3(-3.9, -2.9, 0), Vec3(-3.9 + 2.2 * std::cos(a), -2.9 + 2.2 * std::sin(a), 0)};
    l.width_pt = 0.5f;
    l.object_id = id++;
    p.polylines.push_back(l);
  }
  // Widths 0.25, 0.5, 1, 2 pt.
  const float widths[] = {0.25f, 0.5f, 1.0f, 2.0f};
  for (int i = 0; i < 4; ++i) {
    Polyline l;
    l.points = {Vec3(-1.2, 2.6 - 0.35 * i, 0), Vec3(1.2, 2.6 - 0.35 * i, 0)};
    l.width_pt = widths[i];
    l.object_id = id++;
    p.polylines.push_back(l);
  }
  // Dash patterns along a curve and a straight line, evenly spaced by arc length.
  Polyline wave;
  for (int i = 0; i <= 120; ++i) {
    const double x = -1.2 + 2.4 * i / 120;
    wave.points.push_back(Vec3(x, 1.0 + 0.25 * std::sin(3 * kPi * x), 0));
  }
  wave.dash = {4, 2};
  wave.width_pt = 0.8f;
  wave.color = kBlue;
  wave.object_id = id++;
  p.polylines.push_back(wave);
  Polyline dashdot;
  dashdot.points = {Vec3(-1.2, 0.4, 0), Vec3(1.2, 0.4, 0)};
  dashdot.dash = {6, 2, 1, 2};
  dashdot.color = kRed;
  dashdot.object_id = id++;
  p.polylines.push_back(dashdot);
  // A closed polygon with round joins.
  Polyline tri;
  tri.points = {Vec3(1.9, -0.2, 0), Vec3(3.7, -0.2, 0), Vec3(2.8, 1.3, 0)};
  tri.closed = true;
  tri.width_pt = 1.5f;
  tri.color = kGreen;
  tri.object_id = id++;
  p.polylines.push_back(tri);
  // Flat arrows: a basis and a vector.
  const Vec3 o(0.2, -2.6, 0);
  for (const auto& [v, c] : {std::pair{Vec3(1.6, 0, 0), kBlue}, std::pair{Vec3(0.6, 1.4, 0), kBlue},
                             std::pair{Vec3(2.2, 1.4, 0), kRed}}) {
    Arrow a;
    a.from = o;
    a.to = o + v;
    a.color = c;
    a.object_id = id++;
    p.arrows.push_back(a);
  }
  // Points: filled and hollow.
  for (int i = 0; i < 4; ++i) {
    Point q;
    q.position = Vec3(2.0 + 0.5 * i, 2.4, 0);
    q.radius_pt = 1.5f + 0.7f * float(i);
    q.hollow = i % 2 == 1;
    q.object_id = id++;
    p.points.push_back(q);
  }
  Label l;
  l.text = "x";
  l.anchor = o + Vec3(2.2, 1.4, 0);
  l.placement = Anchor::above_right;
  l.bitmap = test_label_bitmap("x", int(points_to_pixels(kPrimitiveSheetLabelPt, dpi)));
  l.object_id = id++;
  p.labels.push_back(l);
  p.labels.push_back(tag("(a)", vp.x + 8, vp.y + 8, dpi));
  return p;
}

// (b) 3D: opaque and translucent surfaces, hidden lines, outlines.
Panel solids(const Viewport& vp, double dpi) {
  Panel p;
  p.viewport = vp;
  const double e = 22 * kPi / 180, az = -55 * kPi / 180, d = 10.5;
  p.camera.target = Vec3(0.1, 0.2, 0.4);
  p.camera.eye = p.camera.target + d * Vec3(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e));
  p.camera.fov_y_deg = 30;
  int id = 100;
  // An opaque lit sphere; a line and an arrow passing behind it.
  Mesh ball = sphere(Vec3(-1.2, 0.6, 0.6), 0.7, 64);
  ball.color = Rgba{0.85f, 0.55f, 0.35f, 1};
  ball.object_id = id++;
  p.meshes.push_back(ball);
  Polyline behind;
  behind.points = {Vec3(-1.2, 2.6, 0.6), Vec3(-1.2, -1.6, 0.6)};
  behind.hidden = HiddenStyle::dashed;
  behind.width_pt = 1.0f;
  behind.object_id = id++;
  p.polylines.push_back(behind);
  Arrow faded;
  faded.from = Vec3(-2.6, 1.8, 0.4);
  faded.to = Vec3(0.2, 1.2, 0.9);
  faded.hidden = HiddenStyle::faded;
  faded.color = kBlue;
  faded.object_id = id++;
  p.arrows.push_back(faded);
  // Two translucent planes that intersect, and a line piercing both.
  Mesh a = parallelogram(Vec3(0.2, -1.4, -0.6), Vec3(2.2, 0, 0), Vec3(0, 0, 2.0));
  a.color = Rgba{0.43f, 0.66f, 0.86f, 0.45f};
  a.shading = Shading::unlit;
  a.outline = true;
  a.object_id = id++;
  p.meshes.push_back(a);
  Mesh b = parallelogram(Vec3(1.3, -2.4, -0.6), Vec3(0, 2.2, 0), Vec3(0, 0, 2.0));
  b.color = Rgba{0.95f, 0.75f, 0.30f, 0.45f};
  b.shading = Shading::unlit;
  b.outline = true;
  b.object_id = id++;
  p.meshes.push_back(b);
  Polyline pierce;
  pierce.points = {Vec3(-0.2, -1.9, 0.5), Vec3(2.8, -0.6, 0.5)};
  pierce.color = kRed;
  pierce.width_pt = 1.2f;
  pierce.object_id = id++;
  p.polylines.push_back(pierce);
  // Shaded cone arrows (a frame), one opaque cylinder with its outline.
  const Vec3 o(-0.4, -2.2, -0.6);
  const Rgba axes[] = {kRed, kGreen, kBlue};
  for (int i = 0; i < 3; ++i) {
    Arrow c;
    c.from = o;
    c.to = o + Vec3::Unit(i) * 1.1;
    c.head = ArrowHead::cone;
    c.shaft_width_pt = 2.2f;
    c.head_length_pt = 9;
    c.head_width_pt = 6;
    c.color = axes[i];
    c.object_id = id++;
    p.arrows.push_back(c);
  }
  Mesh can = cylinder(Vec3(-2.2, -0.8, -0.6), Vec3(-2.2, -0.8, 0.4), 0.35, 48);
  can.color = Rgba{0.7f, 0.7f, 0.72f, 1};
  can.outline = true;
  can.object_id = id++;
  p.meshes.push_back(can);
  // A translucent sphere with points inside and behind: they show through, dimmed.
  Mesh glass = sphere(Vec3(1.4, 1.6, 1.4), 0.6, 64);
  glass.color = Rgba{0.62f, 0.79f, 0.88f, 0.3f};
  glass.object_id = id++;
  p.meshes.push_back(glass);
  for (int i = 0; i < 5; ++i) {
    Point q;
    q.position = Vec3(1.4 + 0.25 * (i - 2), 1.6 + 0.15 * (i - 2), 1.4 + 0.1 * (i - 2));
    q.radius_pt = 1.6f;
    q.color = Rgba{0.3f, 0.1f, 0.5f, 1};
    q.object_id = id++;
    p.points.push_back(q);
  }
  p.labels.push_back(tag("(b)", vp.x + 8, vp.y + 8, dpi));
  return p;
}

}  // namespace

DrawList primitive_sheet() {
  DrawList list;
  list.width_px = 1600;
  list.height_px = 800;
  list.dpi = 200;
  const auto vps = side_by_side(list.width_px, list.height_px, 2);
  list.panels.push_back(line_art(vps[0], list.dpi));
  list.panels.push_back(solids(vps[1], list.dpi));
  return list;
}

}  // namespace geofig::draw

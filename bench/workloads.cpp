#include "workloads.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "draw/tessellate.h"
#include "draw/typeset_label.h"

namespace geofig::bench {

using draw::Vec3;
constexpr double kPi = std::numbers::pi;

draw::Camera workload_camera(const Vec3& T, double e_deg, double a_deg, double d, double f) {
  const double e = e_deg * kPi / 180, a = a_deg * kPi / 180;
  draw::Camera c;
  c.target = T;
  c.eye = T + d * Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  c.up = Vec3(0, 0, 1);
  c.fov_y_deg = f;
  return c;
}

namespace {
draw::Arrow world_arrow(const Vec3& from, const Vec3& to, double shaft_r, double head_len, double head_r,
                        draw::Rgba color) {
  draw::Arrow a;
  a.from = from;
  a.to = to;
  a.head = draw::ArrowHead::cone;
  a.world_units = true;
  a.shaft_width_pt = float(2 * shaft_r);
  a.head_length_pt = float(head_len);
  a.head_width_pt = float(2 * head_r);
  a.color = color;
  return a;
}
}  // namespace

draw::DrawList w1_dual_basis() {
  draw::DrawList list;
  list.width_px = 1600;
  list.height_px = 1200;
  list.dpi = 300;
  auto p = draw::full_image_panel(list, workload_camera(Vec3(0.8, 0.2, 0.6), 20, -50, 7, 24));
  const Vec3 b[3] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
  const Vec3 dual[3] = {{1, -1, 1}, {0, 1, -1}, {0, 0, 1}};
  const draw::Rgba blue = *draw::parse_hex_color("#1f5fbf"), red = *draw::parse_hex_color("#d6402b");
  const char* names[6] = {"b_1", "b_2", "b_3", "b^*_1", "b^*_2", "b^*_3"};
  const typeset::Typesetter typesetter;
  for (int i = 0; i < 3; ++i) {
    p.arrows.push_back(world_arrow(Vec3::Zero(), b[i], 0.018, 0.14, 0.045, blue));
    p.arrows.push_back(world_arrow(Vec3::Zero(), dual[i], 0.018, 0.14, 0.045, red));
  }
  draw::Mesh patch = draw::parallelogram(Vec3::Zero(), b[0], b[1]);
  patch.color = *draw::parse_hex_color("#6fa8dc");
  patch.color.a = 0.35f;
  patch.shading = draw::Shading::unlit;
  patch.outline = true;
  patch.outline_color = patch.color;
  patch.outline_color.a = 1;
  p.meshes.push_back(patch);
  for (int i = 0; i < 6; ++i) {
    const Vec3 v = i < 3 ? b[i] : dual[i - 3];
    draw::Label l;
    l.text = names[i];
    l.anchor = v + 0.12 * v.normalized();
    l.placement = draw::Anchor::center;
    l.offset_pt = 0;
    // 14 pt at 300 dpi: a cap height of about 40 px, as W1 asks.
    l.bitmap = std::get<draw::LabelBitmap>(draw::typeset_label(typesetter, names[i], 14, list.dpi));
    l.color = i < 3 ? blue : red;
    p.labels.push_back(l);
  }
  list.panels.push_back(p);
  return list;
}

draw::DrawList w2_rotation_frame(int k) {
  draw::DrawList list;
  list.width_px = 1280;
  list.height_px = 720;
  list.dpi = 150;
  auto p = draw::full_image_panel(list, workload_camera(Vec3::Zero(), 20, -40, 7, 22));
  const Vec3 v = Vec3(1, 1, 1).normalized();
  const double theta = 2 * kPi * k / 120;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, v).toRotationMatrix();
  const char* colors[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  const draw::Rgba grey = *draw::parse_hex_color("#888888");
  for (int i = 0; i < 3; ++i) {
    p.arrows.push_back(world_arrow(Vec3::Zero(), R.col(i), 0.025, 0.15, 0.06, *draw::parse_hex_color(colors[i])));
    p.arrows.push_back(world_arrow(Vec3::Zero(), 1.3 * Vec3::Unit(i), 0.010, 0.10, 0.030, grey));
  }
  draw::Polyline axis;
  axis.points = {-1.6 * v, 1.6 * v};
  axis.width_pt = float(1.5 * 72.0 / list.dpi);  // 1.5 px
  axis.dash = {5, 3};
  axis.hidden = draw::HiddenStyle::dashed;
  p.polylines.push_back(axis);
  list.panels.push_back(p);
  return list;
}

draw::DrawList w3_quaternion_sphere(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error("cannot read " + csv_path);
  draw::DrawList list;
  list.width_px = 1600;
  list.height_px = 1200;
  list.dpi = 300;
  auto p = draw::full_image_panel(list, workload_camera(Vec3::Zero(), 20, 35, 7, 24));
  draw::Mesh s = draw::sphere(Vec3::Zero(), 1.0, 96);
  s.color = *draw::parse_hex_color("#9ecae1");
  s.color.a = 0.25f;
  p.meshes.push_back(s);
  std::string line;
  std::getline(in, line);  // header
  const draw::Rgba pair_grey = *draw::parse_hex_color("#555555");
  for (int row = 0; std::getline(in, line); ++row) {
    std::stringstream ss(line);
    double v[11];
    char comma;
    for (int i = 0; i < 11; ++i) ss >> v[i] >> comma;
    const Vec3 pt(v[0], v[1], v[2]);
    draw::Point q;
    q.position = pt;
    q.radius_pt = float(3.0 * 72.0 / list.dpi);  // about 6 px across
    q.color = draw::Rgba{float(v[4]), float(v[5]), float(v[6]), 1};
    q.hidden = draw::HiddenStyle::faded;
    p.points.push_back(q);
    if (row < 50) {
      draw::Point anti = q;
      anti.position = -pt;
      p.points.push_back(anti);
      draw::Polyline l;
      l.points = {pt, -pt};
      l.width_pt = float(1.0 * 72.0 / list.dpi);
      l.color = pair_grey;
      p.polylines.push_back(l);
    }
  }
  list.panels.push_back(p);
  return list;
}

}  // namespace geofig::bench

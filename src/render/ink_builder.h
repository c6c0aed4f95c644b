// Builds the ink of a panel — strokes, points and flat arrowheads — as our
// own triangles in the pixels of the supersampled target, never GL wide
// lines. Each primitive becomes quads that carry its exact shape (segment,
// disc, triangle) so the fragment shader can compute coverage analytically.
#pragma once

#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"

namespace geofig::render {

struct InkVertex {
  float pixel[3];  // x, y in target pixels (y down), NDC depth
  float geom0[4];
  float geom1[4];
  float style[4];  // kind, half width px, hidden style, order
  float color[4];
  float dash[4];
};

enum class InkKind { stroke = 0, point = 1, triangle = 2 };

class InkBuilder {
 public:
  // `view` maps world to target pixels; `px_per_pt` converts sizes.
  InkBuilder(const draw::ViewTransform& view, double px_per_pt) : view_(view), px_per_pt_(px_per_pt) {}

  void polyline(const draw::Polyline& line);
  void point(const draw::Point& p);
  // A flat arrow: stroked shaft up to the head's base, filled triangle head
  // with its tip exactly at `to`.
  void flat_arrow(const draw::Arrow& a);

  const std::vector<InkVertex>& vertices() const { return vertices_; }
  std::vector<InkVertex>& vertices() { return vertices_; }
  int primitives() const { return order_; }

 private:
  struct Projected {
    draw::Vec2 xy;
    double z;
  };
  // Clips the segment to the near plane; false when nothing is left.
  bool project_segment(const draw::Vec3& a, const draw::Vec3& b, Projected& pa, Projected& pb) const;
  void segment_quad(const Projected& a, const Projected& b, double half_width, double arc0,
                    const float style[4], const float color[4], const float dash[4]);
  void stroke_path(const std::vector<draw::Vec3>& pts, bool closed, float width_pt, const draw::Rgba& color,
                   const draw::DashPattern& dash, draw::HiddenStyle hidden);
  void quad(const draw::Vec2& lo, const draw::Vec2& hi, double z, const InkVertex& proto);

  draw::ViewTransform view_;
  double px_per_pt_;
  std::vector<InkVertex> vertices_;
  int order_ = 0;
};

float hidden_code(draw::HiddenStyle h);

}  // namespace geofig::render

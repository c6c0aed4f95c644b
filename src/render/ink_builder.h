// Builds the ink of a panel — strokes, points and flat arrowheads — as our
// own triangles in the pixels of the supersampled target, never GL wide
// lines. Each primitive becomes quads that carry its exact shape (segment,
// disc, triangle) so the fragment shader can compute coverage analytically.
#pragma once

#include <cstddef>
#include <vector>

#include "draw/camera.h"
#include "draw/look.h"
#include "draw/paint_order.h"
#include "draw/primitives.h"
#include "draw/screen_shapes.h"
#include "draw/whole_mark.h"
#include "render/ink_stages.h"
#include "render/ink_vertex.h"
#include "render/shader_contract.h"

namespace geofig::render {

class InkBuilder {
 public:
  // `view` maps world to target pixels; `px_per_pt` converts sizes.
  InkBuilder(const draw::ViewTransform& view, const draw::Camera& camera, double px_per_pt)
      : view_(view), camera_(camera), px_per_pt_(px_per_pt) {}

  void polyline(const draw::Polyline& line);
  void polyline(const draw::Polyline& line, int object_id);
  void point(const draw::Point& p);
  // A flat arrow: stroked shaft up to the head's base, filled triangle head
  // with its tip exactly at `to`.
  void flat_arrow(const draw::Arrow& a);

  // The vertices with whole primitives sorted far to near by their mean depth
  // (stable, so coplanar 2D ink keeps its draw order): ink is composited in
  // painter's order, and anti-aliased edges blend without halos.
  std::vector<InkVertex> sorted_vertices() const;
  // The same vertices in stages, so that an item that draws several quads
  // composites once (render/ink_stages.h).
  InkSchedule schedule() const;
  // The item of the panel's line art the next primitives draw (its index in
  // draw::painted_over's order), and what each item is painted after.
  void set_item(size_t item) { item_ = item; }
  void set_painted_over(draw::PaintedOver over) { painted_over_ = std::move(over); }
  size_t primitives() const { return ranges_.size(); }

 private:
  void segment_quad(const draw::ScreenPoint& a, const draw::ScreenPoint& b, double half_width, double arc0,
                    const float style[4], const float color[4], const float dash[4], double lies_within = 0,
                    const float* whole = nullptr);
  double stroke_attributes(float width_pt, const draw::Rgba& color, const draw::DashPattern& dash, double hidden,
                           int object_id, float style[4], float col[4], float dsh[4]) const;
  void whole_mark(const draw::WholeMarkPath& path, const draw::Polyline& l, int object_id);
  void stroke_path(const std::vector<draw::Vec3>& pts, bool closed, float width_pt, const draw::Rgba& color,
                   const draw::DashPattern& dash, double hidden, int object_id);
  void quad(const draw::Vec2& lo, const draw::Vec2& hi, double z, const InkVertex& proto);

  draw::ViewTransform view_;
  draw::Camera camera_;
  double px_per_pt_;
  // Marks the vertices added since `start` as one primitive of the item
  // `object_id` (0: an item alone) in `color`.
  void close_primitive(size_t start, int object_id, const draw::Rgba& color) {
    if (vertices_.size() > start) ranges_.push_back({start, vertices_.size(), object_id, color, draw::look::PaintGroup::line_art, item_});
  }
  struct Range;
  std::vector<Range> painters_order() const;

  std::vector<InkVertex> vertices_;
  struct Range {
    size_t begin, end;
    int object_id;
    draw::Rgba color;
    draw::look::PaintGroup group = draw::look::PaintGroup::line_art;  // its place in the painter's order
    size_t item = 0;  // the line art it draws (draw::painted_over)
  };
  size_t item_ = 0;
  draw::PaintedOver painted_over_;
  std::vector<Range> ranges_;
};

// The style value the shader reads: the code, plus kHiddenBehindTranslucent when asked.
double hidden_style(draw::HiddenStyle h, bool behind_translucent);

}  // namespace geofig::render

// A filled vector outline: closed contours of straight and cubic Bézier
// segments, filled by the non-zero rule. The vocabulary a glyph's shape is
// handed over in, from the typesetter (which reads it from the font) through
// the DrawList to the vector back end, so none of them depends on another.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace geofig::base {

struct Outline {
  enum class Op : uint8_t { move, line, cubic, close };  // move: 1 point, line: 1, cubic: 3 (two controls, end), close: 0
  std::vector<Op> ops;
  std::vector<std::array<double, 2>> points;

  void move_to(double x, double y) { ops.push_back(Op::move); points.push_back({x, y}); }
  void line_to(double x, double y) { ops.push_back(Op::line); points.push_back({x, y}); }
  void cubic_to(double x1, double y1, double x2, double y2, double x, double y) {
    ops.push_back(Op::cubic);
    points.push_back({x1, y1});
    points.push_back({x2, y2});
    points.push_back({x, y});
  }
  void close() { ops.push_back(Op::close); }
  bool empty() const { return ops.empty(); }
  // A rectangle as one contour (x, y its corner; any signs of w, h).
  void rectangle(double x, double y, double w, double h) {
    move_to(x, y);
    line_to(x + w, y);
    line_to(x + w, y + h);
    line_to(x, y + h);
    close();
  }
};

}  // namespace geofig::base

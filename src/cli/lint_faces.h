// The faces of a panel's items, as lint needs them to tell two faces that
// share an edge from two faces drawn one on the other: a box's or a mesh's
// neighbouring faces, or a plane meeting another along a side, draw the
// common edge twice, and that is the edge as the reader reads it, not a
// stroke hiding its twin; two patches in one plane covering each other are.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "draw/view_tessellation.h"

namespace geofig::cli {

class PanelFaces {
 public:
  // `item_of` names the item an object belongs to (its place in the scene):
  // a box's faces and edges are one item's, as are a plane's patch and outline.
  PanelFaces(const draw::Panel& panel, const draw::ViewGeometry& seen, const std::function<std::string(int)>& item_of);

  // Two strokes of the items of objects `a` and `b` run along each other
  // through `at` on screen, in the direction `along`, each `half_width` px
  // wide at most. True when both items are faces there that meet along that
  // edge in space and lie on either side of it, or fold away from each other
  // (one in front of the other): no area of one is drawn on the other's.
  bool only_share_an_edge(int a, int b, const draw::Vec2& at, const draw::Vec2& along, double half_width) const;

 private:
  struct Triangle {
    draw::Vec3 world[3];
    draw::Vec2 screen[3];
    double depth[3];  // NDC depth, affine across the triangle on screen
    bool opaque = false;  // of a surface of full opacity: what it covers is hidden
  };
  const std::vector<Triangle>* faces(int id) const;
  // The triangles of `faces` that cover the screen point `q`.
  static std::vector<const Triangle*> covering(const std::vector<Triangle>& faces, const draw::Vec2& q);
  static double depth_at(const Triangle& t, const draw::Vec2& q);  // NDC, on its plane
  // Of `faces` (two items' at `q`), those the reader sees there: not behind
  // an opaque one (a wall two solids share lies inside them, seen by nobody).
  std::vector<const Triangle*> seen_at(const std::vector<const Triangle*>& faces, const std::vector<const Triangle*>& others,
                                       const draw::Vec2& q) const;
  static draw::Vec3 normal(const Triangle& t);  // of its plane, of unit length
  bool coplanar(const Triangle& s, const Triangle& t) const;
  double px_per_unit(const draw::Vec3& p) const;
  void add(const std::string& item, const std::vector<draw::Vec3>& positions, const std::vector<uint32_t>& indices,
           bool opaque);

  const draw::Panel& panel_;
  const draw::ViewGeometry& seen_;
  std::function<std::string(int)> item_of_;
  std::map<std::string, std::vector<Triangle>> faces_;  // by item
};

// Beyond the wider stroke's edge by this much (px) a probe looks for the
// faces' area: past the stroke's anti-aliased rim, so it sees the faces and
// not the stroke, and close enough that any face wider on screen than a
// stroke is seen.
inline constexpr double kFaceProbePx = 2.0;
// Two points, or a triangle's corner and another's plane, closer than this
// on screen (px, at the figure's dpi) are one: less than half a pixel apart
// they cannot be told apart in the figure.
inline constexpr double kSamePlacePx = 0.5;
// Two faces' NDC depths at one point closer than this are one depth (a face
// in the plane of the opaque face in front is seen with it, not behind it).
inline constexpr double kSameDepthNdc = 1e-6;

}  // namespace geofig::cli

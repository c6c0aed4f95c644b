#include "vector/stroke_visibility.h"

#include <algorithm>
#include <cmath>

#include "draw/look.h"

namespace geofig::vector {

// Window depth <-> eye depth as shaders/common.glsl has them.
double DepthOracle::biased_window_depth(double z_ndc, double lies_within) const {
  const double n = d_.near, f = d_.far, window = 0.5 * z_ndc + 0.5, z = 2.0 * window - 1.0;
  const double eye = d_.orthographic ? 0.5 * ((f - n) * z + (f + n)) : 2.0 * n * f / (f + n - z * (f - n));
  const double biased = eye * (1.0 - draw::look::kInkDepthBias) - lies_within;  // ink on a surface is not hidden by it
  const double zz = d_.orthographic ? (2.0 * biased - (f + n)) / (f - n) : (f + n - 2.0 * n * f / biased) / (f - n);
  return 0.5 * zz + 0.5;
}

float DepthOracle::at(const std::vector<float>& depth, int x, int y) const {
  x = std::clamp(x, 0, d_.viewport.width - 1);
  y = std::clamp(y, 0, d_.viewport.height - 1);
  return depth[size_t(y) * size_t(d_.viewport.width) + size_t(x)];
}

Sight DepthOracle::classify(const draw::Vec2& px, double z_ndc, double lies_within) const {
  const int layers = int(d_.layers.size());
  if ((!d_.has_opaque && layers == 0) || d_.viewport.width <= 0 || d_.viewport.height <= 0) return {Seen::front, layers};
  const double z = biased_window_depth(z_ndc, lies_within);
  const int x = int(std::floor(px.x())) - d_.viewport.x, y = int(std::floor(px.y())) - d_.viewport.y;
  // The farthest opaque depth within one pixel.
  if (d_.has_opaque && z >= far_within_a_pixel(x, y, [&](int i, int j) { return at(d_.opaque, i, j); }))
    return {Seen::hidden, -1};
  // The PNG draws ink between the layers, back to front: in the first pass
  // whose layer is in front of it, each layer taken at its farthest within
  // one pixel (so ink lying on a surface seen at a slant is in front of it
  // all along). Ink in front of the nearest translucent surface, taken so,
  // goes after every layer, and so does ink behind a layer that has no
  // surface at the pixel itself: ink is decided at one place for a whole
  // part of it (draw/look.h), and a layer whose silhouette crosses that part
  // would otherwise be composited over the pixels of it inside.
  if (layers > 0 && z < far_within_a_pixel(x, y, [&](int i, int j) { return nearest_translucent(i, j); }))
    return {Seen::front, layers};
  for (int k = 0; k < layers; ++k) {
    const std::vector<float>& depth = d_.layer_depths[size_t(k)];
    if (z > far_within_a_pixel(x, y, [&](int i, int j) { return at(depth, i, j); })) {
      const float here = at(depth, x, y);
      return here > 0 && here < 1 ? Sight{Seen::behind_translucent, k} : Sight{Seen::front, layers};
    }
  }
  return {Seen::front, layers};
}

float DepthOracle::nearest_translucent(int x, int y) const {
  float nearest = 1;  // none: the clear value of the PNG's nearest-layer depth
  for (const std::vector<float>& depth : d_.layer_depths) {
    const float d = at(depth, x, y);
    if (d > 0 && d < 1) nearest = std::min(nearest, d);  // 0 and 1: the peels' clear values
  }
  return nearest;
}

std::vector<Run> runs_along(const DepthOracle& oracle, const draw::ScreenPoint& a, const draw::ScreenPoint& b,
                            double lies_within) {
  const auto seen_at = [&](double t) {
    return oracle.classify(a.xy + (b.xy - a.xy) * t, a.z + (b.z - a.z) * t, lies_within);
  };
  const double length = (b.xy - a.xy).norm();
  const int steps = std::max(1, int(std::ceil(length / 0.5)));
  std::vector<Run> runs;
  double t_prev = 0;
  Sight s_prev = seen_at(0);
  runs.push_back({0, 1, s_prev});
  for (int k = 1; k <= steps; ++k) {
    const double t = double(k) / steps;
    const Sight s = seen_at(t);
    if (s != s_prev) {
      // The switch lies in (t_prev, t): bisect to 1/256 px along the segment.
      double lo = t_prev, hi = t;
      while ((hi - lo) * length > 1.0 / 256) {
        const double mid = 0.5 * (lo + hi);
        (seen_at(mid) == s_prev ? lo : hi) = mid;
      }
      const double cut = 0.5 * (lo + hi);
      runs.back().t1 = cut;
      // A switch found between the samples may hide a third class (a sliver
      // narrower than half a pixel): it is taken as the class after it.
      runs.push_back({cut, 1, s});
      s_prev = s;
    }
    t_prev = t;
  }
  return runs;
}

}  // namespace geofig::vector

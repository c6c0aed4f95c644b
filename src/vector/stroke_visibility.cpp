#include "vector/stroke_visibility.h"

#include <algorithm>
#include <cmath>

namespace geofig::vector {

// Window depth <-> eye depth as shaders/common.glsl has them.
double DepthOracle::biased_window_depth(double z_ndc) const {
  const double n = d_.near, f = d_.far, window = 0.5 * z_ndc + 0.5, z = 2.0 * window - 1.0;
  const double eye = d_.orthographic ? 0.5 * ((f - n) * z + (f + n)) : 2.0 * n * f / (f + n - z * (f - n));
  const double biased = eye * (1.0 - 1e-3);  // ink on a surface is not hidden by it (shaders/ink.frag)
  const double zz = d_.orthographic ? (2.0 * biased - (f + n)) / (f - n) : (f + n - 2.0 * n * f / biased) / (f - n);
  return 0.5 * zz + 0.5;
}

float DepthOracle::at(const std::vector<float>& depth, int x, int y) const {
  x = std::clamp(x, 0, d_.viewport.width - 1);
  y = std::clamp(y, 0, d_.viewport.height - 1);
  return depth[size_t(y) * size_t(d_.viewport.width) + size_t(x)];
}

Sight DepthOracle::classify(const draw::Vec2& px, double z_ndc) const {
  const int layers = int(d_.layers.size());
  if ((!d_.has_opaque && layers == 0) || d_.viewport.width <= 0 || d_.viewport.height <= 0) return {Seen::front, layers};
  const double z = biased_window_depth(z_ndc);
  const int x = int(std::floor(px.x())) - d_.viewport.x, y = int(std::floor(px.y())) - d_.viewport.y;
  if (d_.has_opaque) {
    float occluder = 0;  // the farthest opaque depth within one pixel
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) occluder = std::max(occluder, at(d_.opaque, x + i, y + j));
    }
    if (z >= occluder) return {Seen::hidden, -1};
  }
  // The PNG draws ink between the layers, back to front: in the first pass
  // whose layer is in front of it. A layer without a surface at the pixel
  // holds 0: the ink there is in front of the pixel's surfaces, and goes
  // after every layer, not into that pass as the PNG's does, since a vector
  // run is decided along its centre line for its whole width: the run of a
  // rim on its own translucent surface would go under that surface's layer
  // where the centre line leaves it, and be dimmed there on its inner half.
  for (int k = 0; k < layers; ++k) {
    const float layer = at(d_.layer_depths[size_t(k)], x, y);
    if (z > layer) return layer > 0 ? Sight{Seen::behind_translucent, k} : Sight{Seen::front, layers};
  }
  return {Seen::front, layers};
}

std::vector<Run> runs_along(const DepthOracle& oracle, const draw::ScreenPoint& a, const draw::ScreenPoint& b) {
  const auto seen_at = [&](double t) {
    return oracle.classify(a.xy + (b.xy - a.xy) * t, a.z + (b.z - a.z) * t);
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

#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace geofig::scene {

int Animation::frame_count() const {
  int n = 0;
  for (const auto& s : segments) n += s.frames;
  return n;
}

double ease(Easing e, double t) {
  switch (e) {
    case Easing::linear: return t;
    case Easing::in: return t * t;
    case Easing::out: return 1 - (1 - t) * (1 - t);
    case Easing::in_out: return 0.5 - 0.5 * std::cos(std::numbers::pi * t);
  }
  return t;
}

std::map<std::string, double> Animation::params_at(int k) const {
  std::map<std::string, double> p;
  int start = 0;
  for (const auto& s : segments) {
    const int n = std::max(1, s.frames);
    const int local = std::clamp(k - start, 0, n - 1);
    const bool reached = k >= start;
    for (const auto& [name, r] : s.params) {
      // Before a segment starts its parameters sit at their start value only
      // if no earlier segment set them.
      if (!reached) {
        p.emplace(name, r.from);
        continue;
      }
      const double denom = loop ? double(n) : double(std::max(1, n - 1));
      const double t = k >= start + n ? 1.0 : double(local) / denom;
      p[name] = r.from + (r.to - r.from) * ease(r.easing, t);
    }
    start += n;
  }
  return p;
}

std::vector<int> shard_frames(int first, int last, int index, int count) {
  std::vector<int> out;
  for (int k = first; k <= last; ++k) {
    if (k % count == index) out.push_back(k);
  }
  return out;
}

}  // namespace geofig::scene

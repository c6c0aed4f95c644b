#include "golden/compare.h"

#include <algorithm>

#include <cstdlib>

namespace geofig::golden {

namespace {

bool close(const uint8_t* a, const uint8_t* b, int delta) {
  for (int c = 0; c < 4; ++c) {
    if (std::abs(int(a[c]) - int(b[c])) > delta) return false;
  }
  return true;
}

// Whether pixel (x, y) of `a` matches some pixel of `b` within one pixel.
bool matches_nearby(const Pixels& a, const Pixels& b, int x, int y, int delta) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= b.width || v >= b.height) continue;
      if (close(a.at(x, y), b.at(u, v), delta)) return true;
    }
  }
  return false;
}

// Whether the object map `ids` (of a w x h image) has another id than (x, y)'s within one pixel.
bool on_object_edge(const std::vector<uint32_t>& ids, int w, int h, int x, int y) {
  if (ids.size() != size_t(w) * size_t(h)) return false;
  const uint32_t here = ids[size_t(y) * size_t(w) + size_t(x)];
  for (int v = std::max(y - 1, 0); v <= std::min(y + 1, h - 1); ++v) {
    for (int u = std::max(x - 1, 0); u <= std::min(x + 1, w - 1); ++u) {
      if (ids[size_t(v) * size_t(w) + size_t(u)] != here) return true;
    }
  }
  return false;
}

// Whether every channel of `a` at (x, y) lies within the range of `b`'s 3x3
// neighbourhood there, widened by delta.
bool within_neighbourhood(const Pixels& a, const Pixels& b, int x, int y, int delta) {
  const uint8_t* p = a.at(x, y);
  for (int c = 0; c < 4; ++c) {
    int lo = 255, hi = 0;
    for (int v = std::max(y - 1, 0); v <= std::min(y + 1, b.height - 1); ++v) {
      for (int u = std::max(x - 1, 0); u <= std::min(x + 1, b.width - 1); ++u) {
        lo = std::min(lo, int(b.at(u, v)[c]));
        hi = std::max(hi, int(b.at(u, v)[c]));
      }
    }
    if (int(p[c]) < lo - delta || int(p[c]) > hi + delta) return false;
  }
  return true;
}

}  // namespace

Thresholds vector_thresholds(const Thresholds& png) {
  Thresholds t = png;
  t.noise_delta = std::max(png.noise_delta, 48);
  t.max_real_pixels = png.vector_max_real_pixels;
  return t;
}

bool Comparison::passes(const Thresholds& t, long total_pixels) const {
  return size_matches && real <= t.max_real_pixels && double(shift) <= t.max_shift_fraction * double(total_pixels);
}

Comparison compare(const Pixels& actual, const Pixels& expected, const Thresholds& t) {
  Comparison c;
  if (actual.width != expected.width || actual.height != expected.height) {
    c.size_matches = false;
    return c;
  }
  c.classes.assign(size_t(actual.width) * size_t(actual.height), PixelClass::same);
  c.width = actual.width;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const uint8_t* a = actual.at(x, y);
      const uint8_t* e = expected.at(x, y);
      if (a[0] == e[0] && a[1] == e[1] && a[2] == e[2] && a[3] == e[3]) continue;
      PixelClass& k = c.classes[size_t(y) * size_t(actual.width) + size_t(x)];
      if (close(a, e, t.noise_delta)) {
        k = PixelClass::noise;
        ++c.noise;
      } else if (matches_nearby(actual, expected, x, y, t.noise_delta) &&
                 matches_nearby(expected, actual, x, y, t.noise_delta)) {
        k = PixelClass::shift;
        ++c.shift;
      } else {
        k = PixelClass::real;
        ++c.real;
      }
    }
  }
  return c;
}

Comparison compare_vector(const Pixels& actual, const Pixels& expected, const std::vector<uint32_t>& actual_ids,
                          const std::vector<uint32_t>& expected_ids, const Thresholds& t) {
  Comparison c = compare(actual, expected, t);
  if (!c.size_matches) return c;
  const int w = actual.width, h = actual.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      PixelClass& k = c.classes[size_t(y) * size_t(w) + size_t(x)];
      if (k != PixelClass::real) continue;
      if (!on_object_edge(actual_ids, w, h, x, y) && !on_object_edge(expected_ids, w, h, x, y)) continue;
      if (!within_neighbourhood(actual, expected, x, y, t.noise_delta)) continue;
      k = PixelClass::shift;
      --c.real;
      ++c.shift;
    }
  }
  return c;
}

}  // namespace geofig::golden

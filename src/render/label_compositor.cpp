#include "render/label_compositor.h"

#include <algorithm>
#include <cmath>

#include "base/limits.h"
#include "draw/look.h"
#include "draw/screen_ink.h"

namespace geofig::render {

using draw::Vec2;

bool label_fits(const draw::Viewport& vp, int image_width, int image_height, const draw::Label& l, const Vec2& o) {
  const int x0 = int(std::lround(o.x())), y0 = int(std::lround(o.y()));
  const int vx0 = std::max(0, vp.x), vy0 = std::max(0, vp.y);
  const int vx1 = std::min(image_width, vp.x + vp.width), vy1 = std::min(image_height, vp.y + vp.height);
  return x0 >= vx0 && y0 >= vy0 && x0 + l.bitmap.width <= vx1 && y0 + l.bitmap.height <= vy1;
}

std::string clipped_label_warning(const draw::Label& l) {
  return "label " + base::quoted(l.text) + " is clipped at the edge of its panel";
}

namespace {

// Coverage of the halo: the label's coverage dilated by a disc of radius r.
std::vector<uint8_t> dilate(const draw::LabelBitmap& b, int r, int W, int H) {
  std::vector<uint8_t> out(size_t(W) * size_t(H), 0);
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) {
      const uint8_t c = b.coverage[size_t(y) * size_t(b.width) + size_t(x)];
      if (c == 0) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          uint8_t& o = out[size_t(y + r + dy) * size_t(W) + size_t(x + r + dx)];
          o = std::max(o, c);
        }
      }
    }
  }
  return out;
}

void blend(uint8_t* px, const draw::Rgba& c, double alpha) {
  const double rgb[3] = {c.r, c.g, c.b};
  for (int i = 0; i < 3; ++i) px[i] = uint8_t(std::lround(px[i] * (1 - alpha) + 255.0 * rgb[i] * alpha));
}

// The halo's knock-out: the pixel towards what lies under the ink there.
void blend_towards(uint8_t* px, const uint8_t* under, double alpha) {
  for (int i = 0; i < 3; ++i) px[i] = uint8_t(std::lround(px[i] * (1 - alpha) + under[i] * alpha));
}

int halo_px(const draw::Label& l, double px_per_pt) { return std::max(0, int(std::lround(l.halo_pt * px_per_pt))); }

}  // namespace

PixelRect label_halo_rect(const draw::Label& l, const Vec2& anchor_px, double px_per_pt) {
  const Vec2 o = draw::label_origin(l, anchor_px, px_per_pt);
  const int x0 = int(std::lround(o.x())), y0 = int(std::lround(o.y())), r = halo_px(l, px_per_pt);
  return PixelRect{x0 - r, y0 - r, x0 + l.bitmap.width + r, y0 + l.bitmap.height + r};
}

void composite_label(Image& image, const draw::Viewport& vp, const draw::Label& l, const Vec2& anchor_px,
                     double px_per_pt, const draw::Rgba& paper, std::vector<std::string>& warnings,
                     std::vector<uint32_t>* ids, const Image* surfaces) {
  const auto& b = l.bitmap;
  if (b.width <= 0 || b.height <= 0) return;
  const Vec2 o = draw::label_origin(l, anchor_px, px_per_pt);
  const int x0 = int(std::lround(o.x())), y0 = int(std::lround(o.y()));
  const int vx0 = std::max(0, vp.x), vy0 = std::max(0, vp.y);
  const int vx1 = std::min(image.width, vp.x + vp.width), vy1 = std::min(image.height, vp.y + vp.height);
  if (!label_fits(vp, image.width, image.height, l, o)) warnings.push_back(clipped_label_warning(l));
  const int r = halo_px(l, px_per_pt);
  const int W = b.width + 2 * r, H = b.height + 2 * r;
  const std::vector<uint8_t> halo = dilate(b, r, W, H);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const int ix = x0 - r + x, iy = y0 - r + y;
      if (ix < vx0 || iy < vy0 || ix >= vx1 || iy >= vy1) continue;
      uint8_t* px = image.pixel(ix, iy);
      const double h = halo[size_t(y) * size_t(W) + size_t(x)] / 255.0;
      if (h > 0) {
        if (surfaces) blend_towards(px, surfaces->pixel(ix, iy), h * draw::look::kHaloOpacity);
        else blend(px, paper, h * draw::look::kHaloOpacity);
      }
      const int bx = x - r, by = y - r;
      if (bx < 0 || by < 0 || bx >= b.width || by >= b.height) continue;
      const double c = b.coverage[size_t(by) * size_t(b.width) + size_t(bx)] / 255.0 * l.color.a;
      if (c > 0) blend(px, l.color, c);
      if (ids && c > 0.5) (*ids)[size_t(iy) * size_t(image.width) + size_t(ix)] = uint32_t(l.object_id);
    }
  }
}

}  // namespace geofig::render

#include "scene_raster.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "figure/figure_drawlist.h"
#include "pdf_raster.h"
#include "scene/loader.h"
#include "typeset/typesetter.h"

namespace geofig::vector {

namespace {
golden::Pixels pixels(const render::Image& image) { return golden::Pixels{image.width, image.height, image.rgba}; }
}  // namespace

std::string yaml_point(const draw::Vec3& v) {
  return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + "]";
}

draw::DrawList scene_list(const std::string& text) {
  return figure::figure_to_drawlist(scene::load_scene_text(text, "test-scene.yaml"), typeset::Typesetter());
}

std::vector<Rendered> render_with_and_without_line(const draw::DrawList& list, render::Renderer& renderer, size_t line) {
  draw::DrawList bare = list;
  auto& lines = bare.panels.at(0).polylines;
  lines.erase(lines.begin() + long(line));
  std::vector<Rendered> out{{"PNG", pixels(renderer.render(list).image), pixels(renderer.render(bare).image)}};
  auto pdf = pdf_raster(list, renderer), bare_pdf = pdf_raster(bare, renderer);
  if (pdf && bare_pdf) out.push_back({"PDF", std::move(*pdf), std::move(*bare_pdf)});
  return out;
}

std::vector<std::pair<std::string, golden::Pixels>> png_and_pdf(const draw::DrawList& list, render::Renderer& renderer) {
  std::vector<std::pair<std::string, golden::Pixels>> out{{"PNG", pixels(renderer.render(list).image)}};
  if (auto pdf = pdf_raster(list, renderer)) out.push_back({"PDF", std::move(*pdf)});
  return out;
}

bool same_colour(const draw::Rgba& a, const draw::Rgba& b, float tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

bool inked(const golden::Pixels& img, const golden::Pixels& bare, const draw::Vec2& q) {
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      const int x = int(std::floor(q.x())) + i, y = int(std::floor(q.y())) + j;
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const size_t at = (size_t(y) * size_t(img.width) + size_t(x)) * 4;
      for (int c = 0; c < 3; ++c) {
        if (std::abs(int(img.rgba[at + c]) - int(bare.rgba[at + c])) > 60) return true;
      }
    }
  }
  return false;
}

draw::Rgba pixel_at(const golden::Pixels& img, const draw::Vec2& q) {
  const int x = std::clamp(int(std::floor(q.x())), 0, img.width - 1), y = std::clamp(int(std::floor(q.y())), 0, img.height - 1);
  const size_t at = (size_t(y) * size_t(img.width) + size_t(x)) * 4;
  return {img.rgba[at] / 255.0f, img.rgba[at + 1] / 255.0f, img.rgba[at + 2] / 255.0f, img.rgba[at + 3] / 255.0f};
}

}  // namespace geofig::vector

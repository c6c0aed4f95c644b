// A faint cone arrow composites once (render::MeshDraw::once), in the PNG and
// in the rasterised PDF alike: at each pixel its nearest surface alone is
// laid over the paper at its opacity, as its opaque twin's pixel would be,
// not its near and far sides and the shaft inside its head on top of each
// other (a 0.3 arrow read about 0.5 where both faces of its tube overlapped).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "golden/image.h"
#include "pdf_raster.h"
#include "render/renderer.h"
#include "scene_raster.h"

namespace geofig::vector {
namespace {

std::string arrow_scene(double opacity) {
  return "figure: {size: [700, 500], dpi: 300}\n"
         "camera: {elevation: 20, azimuth: -70, target: [0.6, 0, 0.2], distance: 3, fov: 30}\n"
         "draw:\n"
         "  - {vector: [1.2, 0.2, 0.4], style: cone, color: blue, opacity: " +
         std::to_string(opacity) + "}\n";
}

// The largest amount by which `faint` is darker than `opaque` laid over the
// paper at `alpha`, over the pixels whose 5 x 5 neighbourhood the opaque
// arrow covers all of (clear of its anti-aliased rim), in any channel.
int darker_than_once(const golden::Pixels& faint, const golden::Pixels& opaque, double alpha, int* counted) {
  int worst = 0;
  *counted = 0;
  const auto covered = [&](int x, int y) {
    const uint8_t* p = opaque.at(x, y);
    return p[0] + p[1] + p[2] < 700;
  };
  for (int y = 2; y + 2 < opaque.height; ++y) {
    for (int x = 2; x + 2 < opaque.width; ++x) {
      bool inside = true;
      for (int j = -2; j <= 2 && inside; ++j)
        for (int i = -2; i <= 2 && inside; ++i) inside = covered(x + i, y + j);
      if (!inside) continue;
      ++*counted;
      for (int c = 0; c < 3; ++c) {
        const double expected = 255 * (1 - alpha) + opaque.at(x, y)[c] * alpha;
        worst = std::max(worst, int(std::lround(expected - faint.at(x, y)[c])));
      }
    }
  }
  return worst;
}

TEST(FaintConeArrow, CompositesOnceAtItsOpacity) {
  render::Renderer renderer(render::Backend::osmesa);
  const double alpha = 0.3;
  const draw::DrawList faint = scene_list(arrow_scene(alpha)), opaque = scene_list(arrow_scene(1));
  const render::Image f = renderer.render(faint).image, o = renderer.render(opaque).image;
  int counted = 0;
  const int png = darker_than_once(golden::Pixels{f.width, f.height, f.rgba}, golden::Pixels{o.width, o.height, o.rgba},
                                   alpha, &counted);
  EXPECT_GT(counted, 300);
  EXPECT_LE(png, 6) << "PNG: levels darker than the arrow's nearest surface at its opacity";
  const auto faint_pdf = pdf_raster(faint, renderer), opaque_pdf = pdf_raster(opaque, renderer);
  if (!faint_pdf || !opaque_pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  // The opaque arrow is a shaded vector shape in the PDF, the faint one an
  // image of the PNG's surface layers: compared with the opaque PNG.
  const int pdf = darker_than_once(*faint_pdf, golden::Pixels{o.width, o.height, o.rgba}, alpha, &counted);
  EXPECT_LE(pdf, 10) << "PDF: levels darker than the arrow's nearest surface at its opacity";
}

}  // namespace
}  // namespace geofig::vector

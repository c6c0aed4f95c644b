// Cone arrows on a vector page as shaded shapes (vector/cone_arrows.h): no
// image in the PDF, its raster the PNG's within the vector tier, the lit
// colours the shader's, the parts another body hides cut away; and images
// again where the figure asks for surfaces as images.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "draw/tessellate.h"
#include "golden/compare.h"
#include "pdf_raster.h"
#include "render/renderer.h"
#include "vector/vector_figure.h"

namespace geofig::vector {
namespace {

using draw::Vec3;

draw::Arrow cone_arrow(const Vec3& from, const Vec3& to, const draw::Rgba& color) {
  draw::Arrow a;
  a.from = from;
  a.to = to;
  a.head = draw::ArrowHead::cone;
  a.shaft_width_pt = 2.5f;
  a.head_length_pt = 12;
  a.head_width_pt = 8;
  a.color = color;
  return a;
}

// Cone arrows seen every way a lecture's figure sees them: from the side,
// towards the eye (the head's base and the shaft's end cap facing it), away
// from it, two crossing on screen, one passing behind an opaque sphere and
// one through a glass plane.
draw::DrawList cone_arrows(draw::VectorSurfaces surfaces = draw::VectorSurfaces::automatic) {
  draw::DrawList list;
  list.width_px = 360;
  list.height_px = 280;
  list.dpi = 150;
  list.vector_surfaces = surfaces;
  const draw::Camera camera{draw::Projection::perspective, Vec3(4, -5, 3), Vec3(0, 0, 0.3), Vec3(0, 0, 1), 32};
  list.panels.push_back(draw::full_image_panel(list, camera));
  draw::Panel& p = list.panels[0];
  const draw::Rgba blue{0.12f, 0.37f, 0.75f, 1}, red{0.84f, 0.25f, 0.17f, 1}, green{0.2f, 0.6f, 0.3f, 1};
  p.arrows.push_back(cone_arrow(Vec3(-1.5, 0, 0), Vec3(1.2, 0, 0), blue));        // from the side
  p.arrows.push_back(cone_arrow(Vec3(1.2, -1.2, 1.6), Vec3(-0.6, 0.6, 0.6), red)); // away from the eye
  p.arrows.push_back(cone_arrow(Vec3(-1, 1, 0.2), Vec3(0.8, -1, 1.2), green));    // towards it, across the others
  p.arrows.push_back(cone_arrow(Vec3(-1.6, 1.6, 1.4), Vec3(0.4, 1.6, -0.4), red)); // behind the sphere
  draw::Mesh ball = draw::sphere(Vec3(-0.6, 1.3, 0.6), 0.45, 48);
  ball.color = draw::Rgba{0.75f, 0.75f, 0.72f, 1};
  p.meshes.push_back(ball);
  draw::Mesh glass = draw::parallelogram(Vec3(-0.4, -1.6, 0.9), Vec3(0, 1.4, 0), Vec3(0, 0, 1.4));
  glass.color = draw::Rgba{0.43f, 0.66f, 0.86f, 0.35f};
  glass.shading = draw::Shading::unlit;
  p.meshes.push_back(glass);
  int id = 0;  // each its own object, for the edges between them
  for (draw::Arrow& a : p.arrows) a.object_id = ++id;
  for (draw::Mesh& m : p.meshes) m.object_id = ++id;
  return list;
}

std::string as_text(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

// The PDF draws its cone arrows as paths with mesh gradients, the SVG with
// linear ones: no image at all (the sphere is the only other opaque
// surface, and it goes in the opaque image: so here without it).
TEST(ConeArrows, APdfOfConeArrowsHoldsNoImage) {
  draw::DrawList list = cone_arrows();
  list.panels[0].meshes.erase(list.panels[0].meshes.begin());  // the sphere, an image
  render::Renderer renderer(render::Backend::osmesa);
  const std::string pdf = as_text(render_vector_figure(list, renderer, Format::pdf).bytes);
  EXPECT_EQ(pdf.find("/Subtype /Image"), std::string::npos);
  EXPECT_NE(pdf.find("/ShadingType 7"), std::string::npos);  // the mesh gradients
  const std::string svg = as_text(render_vector_figure(list, renderer, Format::svg).bytes);
  EXPECT_EQ(svg.find("<image"), std::string::npos);
  EXPECT_NE(svg.find("<linearGradient"), std::string::npos);
}

TEST(ConeArrows, SurfacesAsImagesStillPutThemInAnImage) {
  const draw::DrawList list = cone_arrows(draw::VectorSurfaces::images);
  render::Renderer renderer(render::Backend::osmesa);
  const std::string pdf = as_text(render_vector_figure(list, renderer, Format::pdf).bytes);
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos);
  EXPECT_EQ(pdf.find("/ShadingType"), std::string::npos);
}

// The rasterised PDF against the PNG: within the vector tier over the whole
// figure, and inside the arrows (where the PNG's pixels are the arrows' and
// not their edges) the shader's colours, the hidden part of the arrow behind
// the sphere cut away, the part behind the glass dimmed by it.
TEST(ConeArrows, TheRasterisedPdfIsThePngsWithinTheVectorTier) {
  const draw::DrawList list = cone_arrows();
  render::RenderSettings settings;
  settings.object_ids = true;  // the edges, as the golden tests find them
  render::Renderer renderer(render::Backend::osmesa, settings);
  const render::RenderResult result = renderer.render(list);
  const render::Image& png = result.image;
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  const golden::Pixels expected{png.width, png.height, png.rgba};
  const golden::Thresholds tier = golden::vector_thresholds({});
  const golden::Comparison c = golden::compare_vector(*pdf, expected, {}, result.object_ids, tier);
  ASSERT_TRUE(c.size_matches);
  EXPECT_LE(c.real, tier.max_real_pixels);
  EXPECT_TRUE(c.passes(tier, long(png.width) * png.height)) << c.real << " real, " << c.shift << " shift";
  // Away from every edge (each pixel and its neighbours alike in the PNG), the
  // colours of the two agree closely: the gradients follow the shader's light.
  long inside = 0, far_off = 0;
  double sum = 0;
  for (int y = 1; y + 1 < png.height; ++y) {
    for (int x = 1; x + 1 < png.width; ++x) {
      const uint8_t* e = png.pixel(x, y);
      if (e[0] > 240 && e[1] > 240 && e[2] > 240) continue;  // paper
      bool flat = true;
      for (int j = -1; j <= 1 && flat; ++j) {
        for (int i = -1; i <= 1 && flat; ++i) {
          const uint8_t* q = png.pixel(x + i, y + j);
          for (int k = 0; k < 3; ++k) flat &= std::abs(int(q[k]) - int(e[k])) <= 6;
        }
      }
      if (!flat) continue;
      const uint8_t* a = &pdf->rgba[(size_t(y) * size_t(pdf->width) + size_t(x)) * 4];
      int worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(e[k])));
      sum += worst;
      ++inside;
      far_off += worst > 12;
    }
  }
  ASSERT_GT(inside, 2000);
  EXPECT_LE(sum / double(inside), 2.0) << "mean of the largest channel difference";
  EXPECT_LE(far_off, inside / 200) << "pixels off by more than 12";
}

}  // namespace
}  // namespace geofig::vector

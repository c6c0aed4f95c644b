// The canvas operations without GL: difference matting and the content crop.
#include <gtest/gtest.h>

#include <cmath>

#include "render/canvas.h"

namespace geofig::render {
namespace {

Image filled(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < im.rgba.size(); i += 4) {
    im.rgba[i] = r;
    im.rgba[i + 1] = g;
    im.rgba[i + 2] = b;
    im.rgba[i + 3] = 255;
  }
  return im;
}

// What the renderer makes of ink of colour c and coverage a over paper p.
uint8_t over(double c, double a, double p) { return uint8_t(std::lround(255 * (c * a + p * (1 - a)))); }

TEST(Canvas, DifferenceMattingRecoversCoverageAndColour) {
  Image white = filled(3, 1, 255, 255, 255), black = filled(3, 1, 0, 0, 0);
  // pixel 0: paper; pixel 1: opaque red ink; pixel 2: a blue stroke's antialiased edge, 40 % covered
  for (Image* im : {&white, &black}) {
    const double p = im == &white ? 1 : 0;
    uint8_t* q = im->pixel(1, 0);
    q[0] = 255, q[1] = 0, q[2] = 0;
    q = im->pixel(2, 0);
    q[0] = over(0.1, 0.4, p), q[1] = over(0.3, 0.4, p), q[2] = over(0.9, 0.4, p);
  }
  const Image t = composite_over(white, black, draw::Rgba{1, 1, 1, 0});
  EXPECT_EQ(t.pixel(0, 0)[3], 0) << "paper is transparent";
  EXPECT_EQ(t.pixel(1, 0)[3], 255);
  EXPECT_EQ(t.pixel(1, 0)[0], 255);
  EXPECT_EQ(t.pixel(1, 0)[1], 0);
  EXPECT_NEAR(t.pixel(2, 0)[3], 102, 1) << "the edge keeps its coverage as alpha";
  EXPECT_NEAR(t.pixel(2, 0)[0], 26, 2) << "and its own colour, not the paper's";
  EXPECT_NEAR(t.pixel(2, 0)[2], 230, 2);
  // Over an opaque paper the composite is what a render on that paper gives.
  const Image grey = composite_over(white, black, draw::Rgba{0.5f, 0.5f, 0.5f, 1});
  EXPECT_EQ(grey.pixel(0, 0)[0], 128);
  EXPECT_EQ(grey.pixel(0, 0)[3], 255);
  EXPECT_NEAR(grey.pixel(2, 0)[1], over(0.3, 0.4, 0.5), 1);
}

TEST(Canvas, ContentBoxHoldsWhatIsDrawnAndItsMargin) {
  Image im = filled(100, 80, 255, 255, 255);
  im.pixel(30, 20)[0] = 0;
  im.pixel(60, 50)[1] = 254;  // the faintest ink counts
  const PixelBox b = content_box(im, draw::kWhite, 5);
  EXPECT_EQ(b.x, 25);
  EXPECT_EQ(b.y, 15);
  EXPECT_EQ(b.width, 60 - 30 + 1 + 10);
  EXPECT_EQ(b.height, 50 - 20 + 1 + 10);
  const PixelBox edge = content_box(im, draw::kWhite, 500);
  EXPECT_EQ(edge.x, 0);
  EXPECT_EQ(edge.width, 100) << "the margin stops at the canvas";
  const PixelBox blank = content_box(filled(10, 10, 255, 255, 255), draw::kWhite, 2);
  EXPECT_EQ(blank.width, 10) << "nothing drawn: the whole canvas";
}

TEST(Canvas, CropCutsTheImageAndItsObjectIdsAlike) {
  Image im = filled(4, 3, 255, 255, 255);
  std::vector<uint32_t> ids(12);
  for (uint32_t i = 0; i < 12; ++i) ids[i] = i;
  im.pixel(2, 1)[0] = 7;
  const PixelBox b{1, 1, 2, 2};
  const Image c = cropped(im, b);
  ASSERT_EQ(c.width, 2);
  EXPECT_EQ(c.pixel(1, 0)[0], 7);
  EXPECT_EQ(cropped(ids, 4, b), (std::vector<uint32_t>{5, 6, 9, 10}));
}

}  // namespace
}  // namespace geofig::render

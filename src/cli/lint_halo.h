// How much of another object's ink a label's halo hides: the halo is the
// paper, almost opaque (draw/look.h), painted all round the label's glyphs
// after every stroke, head and point is drawn, so a label set close to a line
// cuts a piece out of it even where no glyph touches it.
#pragma once

#include <vector>

#include "draw/screen_ink.h"

namespace geofig::cli {

// The halo as the label compositor paints it: every pixel within the halo's
// radius (halo_pt at the figure's dpi, rounded as the compositor rounds it)
// of a glyph pixel, the glyph pixels themselves left out (ink there is the
// label lying on it, a finding of its own).
class LabelHalo {
 public:
  LabelHalo(const draw::Label& label, const draw::LabelInk& glyphs, double px_per_pt);

  // The pixels of `stroke`'s ink (pixel centres within its half width, at
  // least half a pixel so a hairline has some) under the halo.
  int hidden_pixels(const draw::InkStroke& stroke) const;

 private:
  bool covers(int x, int y) const;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;  // the halo's bounds
  std::vector<unsigned char> mask_;               // 1: halo, 2: glyph
};

// The most pixels of another object's ink a halo may hide before lint says
// so: a halo grazing a stroke's edge, or a dot's rim, thins it but leaves it
// whole; beyond this area (a square of 1 pt by 1 pt at the figure's dpi,
// 4 x 4 px at 300 dpi) the reader sees a gap cut out of the line.
double halo_hidden_threshold_px(double px_per_pt);

}  // namespace geofig::cli

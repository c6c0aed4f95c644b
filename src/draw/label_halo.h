// How much of another item's ink a label's halo hides: the halo is the
// paper, almost opaque (draw/look.h), painted all round the label's glyphs
// after every stroke, head and point is drawn, so a label set close to a line
// cuts a piece out of it even where no glyph touches it. One measure for the
// two that must agree on it: label placement ranks a place whose halo hides
// ink below one whose halo does not, and geofig lint reports a halo that does.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "draw/screen_ink.h"

namespace geofig::draw {

// A label's pixels as runs along its rows: (row, first and last column).
// label_ink and label_region give them row by row, left to right, so the
// neighbours on a row are one run, and what is done round each pixel (a disc,
// a candidate place) can be done a span at a time.
struct InkRun {
  int y, x0, x1;
};
std::vector<InkRun> ink_runs(const LabelInk& ink);

// The halo as the label compositor paints it: every pixel within the halo's
// radius (halo_pt at the figure's dpi, rounded as the compositor rounds it)
// of a glyph pixel, the glyph pixels themselves left out (ink there is the
// label lying on it, a finding of its own).
class LabelHalo {
 public:
  LabelHalo(const Label& label, const LabelInk& glyphs, double px_per_pt);

  // The pixels of `stroke`'s ink (pixel centres within its half width, at
  // least half a pixel so a hairline has some) under the halo.
  int hidden_pixels(const InkStroke& stroke) const;

  // The same halo `dx`, `dy` whole pixels on (label_ink rounds a label's
  // origin to whole pixels, so the halo at another place is this one moved).
  // Shares this one's mask: placement moves a halo to every place it tries.
  LabelHalo moved(int dx, int dy) const;

  // Whether the halo's bounds meet the stroke's: where not, it hides none of it.
  bool meets(const InkStroke& stroke) const;

 private:
  // The pixels of the halo's bounds within the stroke's (empty: xa > xb or ya > yb).
  struct Box {
    int xa, ya, xb, yb;
  };
  Box pixels_under(const InkStroke& stroke) const;
  bool covers(int x, int y) const;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;  // the halo's bounds
  std::shared_ptr<const std::vector<unsigned char>> mask_;  // 1: halo, 2: glyph; null: no halo
};

// The most pixels of another item's ink a halo may hide: a halo grazing a
// stroke's edge, or a dot's rim, thins it but leaves it whole; beyond this
// area (a square of 1 pt by 1 pt at the figure's dpi, 4 x 4 px at 300 dpi)
// the reader sees a gap cut out of the line.
double halo_hidden_threshold_px(double px_per_pt);

// The item that drew object `id` (where it is written): a label's is the
// item it labels. Null for an object no item drew.
const std::string* drawing_item(const DrawList& list, int id);

// Whether `label`'s halo hides more of `stroke`'s ink than the allowance,
// where that is a flaw: the stroke is another item's (its own item's ink under
// its halo is how a label sits by what it names) and not a faint band (legible
// under a label, drawn over by nothing).
bool halo_hides_ink(const DrawList& list, const Label& label, const LabelHalo& halo, const InkStroke& stroke,
                    double px_per_pt);

}  // namespace geofig::draw

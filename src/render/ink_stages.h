// An item's ink as one coverage (docs/decisions.md, "An item composites once
// in the PNG too"). The GL ink is quads in painter's order, each composited
// over what lies under it; where two quads of one item overlap (a shaft under
// its head, a path's capsules at every joint, a mesh outline's segments) the
// ink would be laid down twice, darker there: at an opacity below 1 all over
// the overlap, and at full opacity along its anti-aliased edges. So the
// primitives of an item that draws more than one quad go through a scratch
// target: their coverage is taken at its largest there (MAX blending, the
// union of the pieces, as a vector page strokes a path once), then composited
// once over the colour target.
//
// The ink is cut into stages, drawn in order. A direct stage is today's
// drawing: quads composited one by one in painter's order, for primitives of
// a single quad, which cannot overlap themselves. A one-coverage stage is
// drawn into the scratch target and composited once over its boxes; the
// items in it must not meet each other (their pixel boxes are apart), since
// MAX would merge two items into one. A primitive moves to an earlier stage
// only past ink whose box it does not meet, so the painter's order of ink
// that overlaps is kept exactly (as the vector pages group a faint item's
// pieces, vector/vector_figure.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "draw/primitives.h"
#include "render/ink_vertex.h"
#include "render/pixel_rect.h"

namespace geofig::render {

// One primitive of InkBuilder's, in painter's order: its vertices, the item it
// belongs to (primitives of one item and one colour share one coverage), and
// where it can put ink.
struct InkPrimitive {
  size_t begin = 0, end = 0;  // into the vertices
  int item = 0;               // the object id; a primitive of no object is an item alone
  draw::Rgba color;
  PixelRect box;
  std::vector<PixelRect> quad_boxes;  // within it, each quad's (a long curve's box is most of the panel)
  size_t quads() const { return (end - begin) / 6; }
};

struct InkStage {
  size_t begin = 0, end = 0;  // into InkSchedule::vertices
  bool one_coverage = false;
  std::vector<PixelRect> boxes;  // one_coverage: where the scratch target holds ink, pairwise apart
};

struct InkSchedule {
  std::vector<InkVertex> vertices;  // the primitives' vertices, stage by stage
  std::vector<InkStage> stages;
};

// The stages of `primitives` (painter's order) over `vertices`.
InkSchedule schedule_ink(const std::vector<InkVertex>& vertices, const std::vector<InkPrimitive>& primitives);

}  // namespace geofig::render

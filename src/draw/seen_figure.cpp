#include "draw/seen_figure.h"

namespace geofig::draw {

SeenFigure see_figure(DrawList list) {
  SeenFigure seen;
  seen.list = std::move(list);
  const double px_per_pt = seen.px_per_pt();
  seen.views.reserve(seen.list.panels.size());
  for (const Panel& p : seen.list.panels) {
    seen.views.push_back(p.viewport.width > 0 && p.viewport.height > 0 ? tessellate_for_view(p, px_per_pt)
                                                                        : ViewGeometry{});
  }
  return seen;
}

}  // namespace geofig::draw

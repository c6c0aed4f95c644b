// Cairo names the parts of an SVG (surfaces, images, clips, masks, patterns)
// with counters shared by the whole process, so the second figure a process
// writes gets other ids than the first. Renumbered here in order of first
// appearance, the SVG of a figure is the same bytes whatever was written before.
#pragma once

#include <cstdint>
#include <vector>

namespace geofig::vector {

std::vector<uint8_t> renumber_svg_ids(const std::vector<uint8_t>& svg);

}  // namespace geofig::vector

// The steps of a build (figure: {steps: N}) an item is drawn in, as beamer's
// overlay specifications read them: `show: 2-` (from step 2 on), `show: 1-3`,
// `show: -2` (up to step 2), `show: 3` (only step 3), `show: [1, 3]` (a list
// of those), and `hide:` the same way for the steps it is left out of. An item
// not drawn in a step is not drawn at all there: no outline, no label, and it
// hides nothing.
#pragma once

#include <vector>

#include "scene/yaml_access.h"

namespace geofig::scene {

// The steps of a build at most (docs/limits.md): each is a page of the PDF and
// a file of PNG or SVG. Kept with the steps, not in base/limits.h, which every
// module includes.
inline constexpr int kMaxSteps = 100;

// The steps 1..`steps` that `n` names, as flags (index 0 is step 1). Refused
// at the node (or at the list entry) that is no step or range, or that
// reaches outside 1..steps; `key` (show, hide) names it in the message.
std::vector<bool> read_step_set(const Reader& r, const YAML::Node& n, int steps, const char* key);

// Whether the item is drawn at `step` of `steps`: its show: (all steps when
// it has none) less its hide:. An item with show: or hide: in a figure without
// steps is refused.
bool item_shown_at_step(const Reader& r, const YAML::Node& item, int steps, int step);

}  // namespace geofig::scene

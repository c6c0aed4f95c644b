// What the fit tells the reader about labels no framing shows whole
// (draw/camera_fit_loop.h), said the one way by render and lint: the note
// that names the label and what would fit, at its item's place, and not the
// compositor's "is clipped" for the same label besides — one finding, the
// one that says what to do.
#pragma once

#include <cstdio>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "draw/seen_figure.h"

namespace geofig::cli {

// The labels (object ids) a framing note of any of `figures` names: a
// build's steps share one framing, and its note is said once, in the first
// step that shows the label cut.
std::set<int> framed_labels(std::span<const draw::SeenFigure> figures);

// `warnings` (the compositor's, render::clipped_label_warning among them)
// without the clipped warning of a label in `framed`.
std::vector<std::string> without_framed_clips(std::vector<std::string> warnings, const draw::DrawList& list,
                                              const std::set<int>& framed);

// Prints each framing note of `seen` as `place: warning: message<suffix>`,
// the place its item's (the scene's own where it has none).
void print_framing_notes(const draw::SeenFigure& seen, const std::string& scene, const std::string& suffix,
                         std::FILE* messages);

}  // namespace geofig::cli

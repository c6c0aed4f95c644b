// A build (figure: {steps: N}): the scene evaluated once per step, as the
// pages of one PDF and numbered PNG or SVG files, every step with the same
// page box and framing — the camera fitted and the canvas cropped over what
// all the steps draw together, so nothing moves from step to step — while
// hidden lines, fading and label placement are each step's own.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/scene_render.h"
#include "draw/seen_figure.h"
#include "render/canvas.h"
#include "render/renderer.h"
#include "scene/loader.h"
#include "typeset/typesetter.h"

namespace geofig::cli {

// Step k's name, <stem>-<k>, of its files (<stem>-<k>.png) and its golden:
// k from 1, as beamer counts its overlays, padded with zeros to the digits of
// the last step (so that the files of a build of 12 steps sort in order).
std::string step_name(const std::string& stem, int step, int steps);

// Every step of the build, evaluated with `params` and the command's size
// options (`o`; none when null) and seen together. Throws SceneError, its
// message ending in " (step K)".
std::vector<draw::SeenFigure> see_build_steps(const scene::SceneDocument& doc, const std::map<std::string, double>& params,
                                              const RenderOptions* o, const typeset::Typesetter& typesetter,
                                              std::vector<scene::Figure>* figures = nullptr);

// The steps rasterised with one page box: the whole canvas, or, for a figure
// cropped to its content, the box that holds every step's content; each
// image (and its object ids) is that box's pixels. Throws as the renderer does.
struct BuildRasters {
  std::vector<render::RenderResult> steps;
  render::PixelBox page;
};
BuildRasters render_build_rasters(const std::vector<draw::SeenFigure>& steps, render::Renderer& renderer);

// render for a scene with steps: one PDF of a page per step, PNG and SVG as a
// file per step (step_name; -o FILE.png names FILE-1.png …), and the
// beamer lines that show them step by step. Nothing is written when a step
// has bad input. `files` receives the files it loaded, `outputs` those it writes.
Outcome render_build(const std::filesystem::path& path, const scene::SceneDocument& doc, const RenderOptions& o,
                     render::Renderer& renderer, const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files, std::vector<std::filesystem::path>* outputs);

}  // namespace geofig::cli

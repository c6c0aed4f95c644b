// Rendering scene files with one renderer: shared by render and watch.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render/frame_writer.h"
#include "render/renderer.h"
#include "scene/figure.h"
#include "typeset/typesetter.h"

namespace geofig::cli {

struct RenderOptions {
  std::filesystem::path out_dir = "figures";
  std::optional<std::pair<int, int>> size;
  std::optional<double> dpi;
  render::Backend backend = render::Backend::osmesa;
  std::map<std::string, double> params;  // --param NAME=VALUE: fixes a scene parameter
};

// Parses the options shared by render and watch; prints and returns false on a bad one.
bool parse_render_options(const std::vector<std::string>& args, RenderOptions& o, std::vector<std::string>& inputs,
                          const char* help);

// Applies --size and --dpi to an evaluated scene.
void apply_overrides(scene::Figure& f, const RenderOptions& o);

// The scene files named: files as given, directories' *.yaml in name order.
// Prints an error and returns nullopt for a path that does not exist.
std::optional<std::vector<std::filesystem::path>> collect_scenes(const std::vector<std::string>& paths);

enum class Outcome { written, bad_input, environment };

// Loads, checks and renders one scene; queues its PNG on `writer`. Prints
// diagnostics (file:line:col: error: …) and warnings to stderr. Nothing is
// written for a scene that fails. `files` receives the files it loaded.
Outcome render_scene(const std::filesystem::path& scene, const RenderOptions& o, render::Renderer& renderer,
                     const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files = nullptr);

}  // namespace geofig::cli

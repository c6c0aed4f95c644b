#include "cli/scene_render.h"

#include <algorithm>
#include <cstdio>

#include "draw/figure_drawlist.h"
#include "scene/loader.h"

namespace geofig::cli {

void apply_overrides(scene::Figure& f, const RenderOptions& o) {
  if (o.size) {
    f.width_px = o.size->first;
    f.height_px = o.size->second;
  }
  if (o.dpi) f.dpi = *o.dpi;
}

std::optional<std::vector<std::filesystem::path>> collect_scenes(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> out;
  for (const auto& a : paths) {
    const std::filesystem::path p(a);
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> dir;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") dir.push_back(e.path());
      }
      std::sort(dir.begin(), dir.end());
      out.insert(out.end(), dir.begin(), dir.end());
    } else if (std::filesystem::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      std::fprintf(stderr, "%s: error: no such scene file or directory\n", a.c_str());
      return std::nullopt;
    }
  }
  return out;
}

Outcome render_scene(const std::filesystem::path& path, const RenderOptions& o, render::Renderer& renderer,
                     const typeset::Typesetter& typesetter, render::FrameWriter& writer,
                     std::vector<std::string>* files) {
  draw::DrawList list;
  try {
    scene::Figure figure = scene::load_scene(path.string(), o.params);
    if (files) *files = figure.loaded_files;
    apply_overrides(figure, o);
    list = draw::figure_to_drawlist(figure, typesetter);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.formatted().c_str());
    return Outcome::bad_input;
  }
  if (auto why = render::check_limits(list, renderer.settings())) {
    std::fprintf(stderr, "%s: error: %s\n", path.string().c_str(), why->c_str());
    return Outcome::bad_input;
  }
  try {
    auto result = renderer.render(list);
    for (const auto& w : result.warnings) std::fprintf(stderr, "%s: warning: %s\n", path.string().c_str(), w.c_str());
    const auto out = o.out_dir / (path.stem().string() + ".png");
    writer.submit(out, std::move(result.image), list.dpi);
    std::printf("%s -> %s\n", path.string().c_str(), out.string().c_str());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "%s: error: %s\n", path.string().c_str(), e.what());
    return Outcome::environment;
  }
  return Outcome::written;
}

}  // namespace geofig::cli

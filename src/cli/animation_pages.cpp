#include "cli/animation_pages.h"

#include <cstdio>

#include "figure/figure_drawlist.h"
#include "render/atomic_file.h"
#include "render/renderer.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

int write_animation_pdf(const scene::SceneDocument& doc, const RenderOptions& o, const std::filesystem::path& scene,
                        int first, int last) {
  const std::string stem = scene.stem().string();
  const std::filesystem::path file = o.out_dir / (stem + ".pdf");
  try {
    const typeset::Typesetter typesetter;
    render::Renderer renderer(o.backend);
    vector::PdfPages pages;
    for (int k = first; k <= last; ++k) {
      const std::string frame = " (frame " + std::to_string(k) + ")";
      draw::SeenFigure seen;
      try {
        scene::Figure f = scene::evaluate_scene(doc, o.params, k);
        apply_overrides(f, o);
        seen = figure::see_scene_figure(f, typesetter);
      } catch (const scene::SceneError& e) {
        std::fprintf(stderr, "%s%s\n", e.formatted().c_str(), frame.c_str());
        return 1;
      }
      auto why = render::check_limits(seen.list, renderer.settings());
      if (!why) why = vector::check_vector_limits(seen.list);
      if (why) {
        std::fprintf(stderr, "%s: error: %s%s\n", scene.string().c_str(), why->c_str(), frame.c_str());
        return 1;
      }
      for (const auto& w : pages.add(seen, renderer, std::nullopt, o.label_glyphs)) {
        std::fprintf(stderr, "%s: warning: %s%s\n", scene.string().c_str(), w.c_str(), frame.c_str());
      }
    }
    render::write_file_atomically(file, pages.finish());
  } catch (const std::exception& e) {  // no context, no fonts, Cairo, an unwritable file
    std::fprintf(stderr, "geofig animate: error: %s\n", e.what());
    return 2;
  }
  std::printf("wrote %s (%d pages)\n", file.string().c_str(), last - first + 1);
  // The animate package's own line: every page of <stem>.pdf at the scene's rate.
  std::printf("\\animategraphics[controls%s]{%.6g}{%s}{}{}\n", doc.animation->loop ? ",loop" : "", doc.animation->fps,
              stem.c_str());
  return 0;
}

}  // namespace geofig::cli

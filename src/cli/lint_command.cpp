#include <cstdio>

#include "cli/build_steps.h"
#include "cli/commands.h"
#include "cli/figure_lint.h"
#include "cli/options.h"
#include "cli/scene_render.h"
#include "figure/figure_drawlist.h"
#include "scene/alt_text.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {
constexpr const char* kLintHelp =
    "usage: geofig lint SCENE_OR_DIR... [--alt] [--param NAME=VALUE]...\n"
    "\n"
    "Looks at each scene as it would be drawn, renders nothing and writes nothing, and reports as\n"
    "file:line:col: warning: … each label that lies on a stroke or a point or overprints another\n"
    "label, each label or object cut at the edge of its panel, each stroke drawn on top of another\n"
    "of the same colour and width, each arc of no length on the figure. An animated scene is looked\n"
    "at in its first frame (--param picks another). --alt reports each figure with no alt text\n"
    "(figure: {alt: …}, or an alt on every panel), the words a screen reader gives for it. Exit 0 when it found nothing, 1 when it found\n"
    "something or a scene has bad input (reported as file:line:col: error: …), 2 when the fonts are\n"
    "missing.\n";
}  // namespace

int lint_command(const Args& args) {
  Options given;
  RenderOptions o;
  if (auto done = start_rendering_command("lint", {{"--param", "", "NAME=VALUE"}, {"--alt", "", ""}}, args, kLintHelp, 1, SIZE_MAX, given, o)) {
    return *done;
  }
  const bool alt = given.has("--alt");
  const auto scenes = collect_scenes(given.operands, true);
  if (!scenes) return 1;
  try {
    const typeset::Typesetter typesetter;
    int status = 0;
    for (const auto& path : *scenes) {
      std::vector<draw::SeenFigure> steps;  // one figure, or each step of a build
      bool lacks_alt = false;
      try {
        const scene::SceneDocument doc = read_scene(path);
        std::vector<scene::Figure> figures;
        if (doc.steps > 0) {
          steps = see_build_steps(doc, o.params, nullptr, typesetter, &figures);
        } else {
          figures.push_back(scene::evaluate_scene(doc, o.params));
          steps.push_back(figure::see_scene_figure(figures.front(), typesetter));
        }
        lacks_alt = scene::lacks_alt_text(figures.front());
      } catch (const scene::SceneError& e) {
        std::fprintf(stderr, "%s\n", e.formatted().c_str());
        status = 1;
        continue;
      }
      const std::string file = path == kStandardInput ? kStandardInputName : path.string();
      if (alt && lacks_alt) {
        std::printf("%s: warning: the figure has no alt text: give figure: {alt: …}, what it shows in a sentence, "
                    "or an alt on every panel\n", file.c_str());
        status = 1;
      }
      for (size_t k = 0; k < steps.size(); ++k) {
        const draw::DrawList& list = steps[k].list;
        const std::string step = steps.size() > 1 ? " (step " + std::to_string(k + 1) + ")" : "";
        for (const LintFinding& f : lint_figure(steps[k])) {
          const auto at = list.object_at.find(f.object_id);
          std::printf("%s: warning: %s%s\n", at == list.object_at.end() ? file.c_str() : at->second.c_str(),
                      f.message.c_str(), step.c_str());
          status = 1;
        }
      }
    }
    return status;
  } catch (const std::exception& e) {  // missing fonts
    report_error("lint", e.what());
    return 2;
  }
}

}  // namespace geofig::cli

#include <cstdio>
#include <map>
#include <set>

#include "cli/build_steps.h"
#include "cli/commands.h"
#include "cli/figure_lint.h"
#include "cli/framing_warnings.h"
#include "cli/options.h"
#include "cli/scene_render.h"
#include "cli/whole_numbers.h"
#include "figure/figure_drawlist.h"
#include "scene/alt_text.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {
constexpr const char* kLintHelp =
    "usage: geofig lint SCENE_OR_DIR... [--alt] [--frames A:B] [--param NAME=VALUE]...\n"
    "\n"
    "Looks at each scene as it would be drawn, renders nothing and writes nothing, and reports as\n"
    "file:line:col: warning: … each label that lies on a stroke or a point or overprints another\n"
    "label or lies in its halo, each label whose halo hides more than 1 pt² of another item's ink, each label or\n"
    "object cut at the edge of its panel, each stroke drawn on top of another of the same colour and width (not two\n"
    "faces' outlines along the edge they share, nor two opaque solids' shared wall), each arc of no length on the figure,\n"
    "all of it ink as the reader sees it (a line an opaque surface hides counts as it is drawn: not at all with hidden: hide).\n"
    "An animated scene is looked\n"
    "at in every frame, trails included, and a build in every step, each finding once with the first\n"
    "frame that shows it and how many do (--frames A:B looks at frames A to B only, for a long one). --alt reports each figure with no alt text\n"
    "(figure: {alt: …}, or an alt on every panel), the words a screen reader gives for it. Exit 0 when it found nothing, 1 when it found\n"
    "something or a scene has bad input (reported as file:line:col: error: …), 2 when the fonts are\n"
    "missing.\n";
}  // namespace

int lint_command(const Args& args) {
  Options given;
  RenderOptions o;
  if (auto done = start_rendering_command("lint", {{"--param", "", "NAME=VALUE"}, {"--alt", "", ""}, {"--frames", "", "A:B"}},
                                          args, kLintHelp, 1, SIZE_MAX, given, o)) {
    return *done;
  }
  const bool alt = given.has("--alt");
  std::optional<std::pair<std::int64_t, std::int64_t>> frames;
  if (auto v = given.value("--frames")) {
    frames = parse_whole_pair(*v, ':');
    if (!frames || frames->first > frames->second) {
      report_error("lint", "--frames is A:B, the first and the last frame to look at (0-based, A <= B)");
      return 1;
    }
  }
  const auto scenes = collect_scenes(given.operands, true);
  if (!scenes) return 1;
  try {
    const typeset::Typesetter typesetter;
    int status = 0;
    for (const auto& path : *scenes) {
      const std::string file = path == kStandardInput ? kStandardInputName : path.string();
      // Each finding, where it is and what it says, with the first frame that
      // shows it and how many do, in the order first found.
      struct Seen {
        int first_frame = 0, frames = 0;
      };
      std::vector<std::pair<std::string, std::string>> order;
      std::map<std::pair<std::string, std::string>, Seen> found;
      bool animated = false, lacks_alt = false;
      try {
        const scene::SceneDocument doc = read_scene(path);
        animated = doc.animation.has_value();
        int first = 0, last = animated ? doc.animation->frame_count() - 1 : 0;
        if (animated && frames) {
          first = int(std::min<std::int64_t>(frames->first, last));
          last = int(std::min<std::int64_t>(frames->second, last));
        }
        // The findings of one view of the figure: frame k of an animation, or
        // a step of a build (`step` names it after each message).
        const auto note = [&](const draw::SeenFigure& seen, int k, const std::string& step, const std::set<int>& framed) {
          for (const LintFinding& f : lint_figure(seen, framed)) {
            const auto at = seen.list.object_at.find(f.object_id);
            const std::pair<std::string, std::string> key{at == seen.list.object_at.end() ? file : at->second,
                                                          f.message + step};
            Seen& s = found[key];
            if (s.frames++ == 0) {
              s.first_frame = k;
              order.push_back(key);
            }
          }
        };
        if (doc.steps > 0) {
          std::vector<scene::Figure> figures;
          const std::vector<draw::SeenFigure> steps = see_build_steps(doc, o.params, nullptr, typesetter, &figures);
          lacks_alt = scene::lacks_alt_text(figures.front());
          const std::set<int> framed = framed_labels(steps);  // said once, in the first step that shows it
          for (size_t k = 0; k < steps.size(); ++k) {
            note(steps[k], int(k), steps.size() > 1 ? " (step " + std::to_string(k + 1) + ")" : "", framed);
          }
        } else {
          for (int k = first; k <= last; ++k) {
            const scene::Figure figure = scene::evaluate_scene(doc, o.params, k);
            lacks_alt = scene::lacks_alt_text(figure);
            note(figure::see_scene_figure(figure, typesetter), k, "", {});
          }
        }
      } catch (const scene::SceneError& e) {
        std::fprintf(stderr, "%s\n", e.formatted().c_str());
        status = 1;
        continue;
      }
      if (alt && lacks_alt) {
        std::printf("%s: warning: the figure has no alt text: give figure: {alt: …}, what it shows in a sentence, "
                    "or an alt on every panel\n", file.c_str());
        status = 1;
      }
      for (const auto& key : order) {
        const Seen& s = found[key];
        std::string when;
        if (animated) {
          when = " (frame " + std::to_string(s.first_frame) +
                 (s.frames > 1 ? ", and " + std::to_string(s.frames - 1) + " more frame" + (s.frames > 2 ? "s" : "") : "") + ")";
        }
        std::printf("%s: warning: %s%s\n", key.first.c_str(), key.second.c_str(), when.c_str());
        status = 1;
      }
    }
    return status;
  } catch (const std::exception& e) {  // missing fonts
    report_error("lint", e.what());
    return 2;
  }
}

}  // namespace geofig::cli

// geofig — figures of robotics geometry, headless, into PNG files.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "render/huge_pages.h"
#include "scene/diagnostic.h"

namespace {

constexpr const char* kUsage =
    "usage: geofig <command> [options]\n"
    "\n"
    "commands:\n"
    "  render FILE_OR_DIR... [-o DIR|FILE.png|FILE.pdf|FILE.svg] [--format png|pdf|svg] [--size WxH]\n"
    "                        [--dpi N] [--backend osmesa|egl]\n"
    "                        render scenes into DIR/<stem>.png (default figures/), PDF or SVG\n"
    "  inspect FILE          print every named object of a scene as JSON\n"
    "  watch FILE [-o DIR]   re-render whenever the scene or a file it loads is saved\n"
    "  animate SCENE -o DIR [--frames A:B] [--shard K/N] [--jobs J] [--video FILE.mp4]\n"
    "                        render the frames of an animated scene\n"
    "  check SCENE... --golden DIR [--report DIR] [--against SCENE]\n"
    "                        compare scenes with their golden images; a report when any fails\n"
    "  accept NAME...|--all --golden DIR --reason WHY [--report DIR]\n"
    "                        make a checked candidate the golden (the only way a golden changes)\n"
    "  lint SCENE_OR_DIR...  report labels on strokes, cut objects and other flaws; renders nothing\n"
    "  sheet [-o FILE] [--labels] [--backend osmesa|egl]\n"
    "                        the primitive sheet, or the label sheet\n"
    "  --help, --version\n"
    "\n"
    "`geofig COMMAND --help` says more. Options take `--name value` or `--name=value`; `--` ends\n"
    "them. Exit status: 0 success, 1 bad input, 2 environment failure (no GL context, unwritable\n"
    "output, missing fonts), 128+N stopped by signal N.\n";

}  // namespace

int main(int argc, char** argv) {
  geofig::render::relaunch_with_huge_pages(argv);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") {
    std::puts("geofig " GEOFIG_VERSION);
    return 0;
  }
  const geofig::cli::Args rest(args.begin() + 1, args.end());
  if (args[0] == "render") return geofig::cli::render_command(rest);
  if (args[0] == "inspect") return geofig::cli::inspect_command(rest);
  if (args[0] == "watch") return geofig::cli::watch_command(rest);
  if (args[0] == "animate") return geofig::cli::animate_command(rest);
  if (args[0] == "check") return geofig::cli::check_command(rest);
  if (args[0] == "accept") return geofig::cli::accept_command(rest);
  if (args[0] == "sheet") return geofig::cli::sheet_command(rest);
  if (args[0] == "lint") return geofig::cli::lint_command(rest);
  const std::string guess =
      geofig::scene::closest(args[0], {"render", "inspect", "watch", "animate", "check", "accept", "sheet", "lint"});
  std::fprintf(stderr, "geofig: error: unknown command '%s'%s (geofig --help lists them)\n", args[0].c_str(),
               guess.empty() ? "" : ("; did you mean '" + guess + "'?").c_str());
  return 1;
}

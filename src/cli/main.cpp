// geofig — figures of robotics geometry, headless, into PNG, PDF and SVG files.
#include <cstdio>
#include <string>
#include <vector>

#include "base/process_profile.h"
#include "cli/commands.h"
#include "render/huge_pages.h"
#include "scene/diagnostic.h"

namespace {

constexpr const char* kUsage =
    "usage: geofig <command> [options]\n"
    "\n"
    "commands:\n"
    "  render FILE_OR_DIR... [-o DIR|FILE.png|FILE.pdf|FILE.svg|FILE.pdf_tex] [--format png|pdf|svg|pdf_tex]\n"
    "                        [--vector-labels outlines|text] [--size WxH] [--dpi N] [--backend osmesa|egl]\n"
    "                        render scenes into DIR/<stem>.png (default figures/), PDF, SVG, or a PDF\n"
    "                        whose labels LaTeX sets (pdf_tex)\n"
    "  inspect FILE          print every named object of a scene as JSON\n"
    "  watch FILE [-o DIR|FILE.png|FILE.pdf|FILE.svg]\n"
    "                        re-render whenever the scene or a file it loads is saved\n"
    "  serve SCENE_OR_DIR [--port N] [--open]\n"
    "                        a local page of the figure, re-rendered on save; turn its camera and\n"
    "                        write it back\n"
    "  animate SCENE -o DIR [--frames A:B] [--shard K/N] [--jobs J] [--video FILE.mp4]\n"
    "                        render the frames of an animated scene\n"
    "  check SCENE... --golden DIR [--report DIR] [--against SCENE]\n"
    "                        compare scenes with their golden images; a report when any fails\n"
    "  accept NAME...|--all --golden DIR --reason WHY [--report DIR]\n"
    "                        make a checked candidate the golden (the only way a golden changes)\n"
    "  report DIR            one page linking the reports of many checks (a ctest run's)\n"
    "  lint SCENE_OR_DIR...  report labels on strokes, cut objects and other flaws; renders nothing\n"
    "  sheet [-o FILE] [--labels] [--backend osmesa|egl]\n"
    "                        the primitive sheet, or the label sheet\n"
    "  --help, -V, --version, help [COMMAND]\n"
    "\n"
    "`geofig COMMAND --help` (or `geofig help COMMAND`) says more. Options take `--name value` or\n"
    "`--name=value`; `--` ends them. Exit status: 0 success, 1 bad input, 2 environment failure (no\n"
    "GL context, unwritable output, missing fonts), 128+N stopped by signal N.\n";

// The commands, by name: what main dispatches on, and what a misspelt one is matched against.
struct Command {
  const char* name;
  int (*run)(const geofig::cli::Args&);
};
constexpr Command kCommands[] = {
    {"render", geofig::cli::render_command}, {"inspect", geofig::cli::inspect_command},
    {"watch", geofig::cli::watch_command},   {"animate", geofig::cli::animate_command},
    {"check", geofig::cli::check_command},   {"accept", geofig::cli::accept_command},
    {"report", geofig::cli::report_command}, {"sheet", geofig::cli::sheet_command},
    {"lint", geofig::cli::lint_command},     {"serve", geofig::cli::serve_command},
};

// Runs the command `name` with `args`, or reports it unknown (with a did-you-mean).
int run_command(const std::string& name, const geofig::cli::Args& args) {
  std::vector<std::string> names;
  for (const Command& c : kCommands) {
    if (name == c.name) return c.run(args);
    names.emplace_back(c.name);
  }
  const std::string guess = geofig::scene::closest(name, names);
  std::fprintf(stderr, "geofig: error: unknown command '%s'%s (geofig --help lists them)\n", name.c_str(),
               guess.empty() ? "" : ("; did you mean '" + guess + "'?").c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  geofig::base::ProcessProfile::get();  // "since main" starts here
  geofig::render::back_the_heap_with_huge_pages();
  const std::vector<std::string> args(argv + 1, argv + argc);
  // `geofig help` is the overview, `geofig help CMD` is `geofig CMD --help`, as git's.
  const bool help = !args.empty() && args[0] == "help";
  const bool overview = help && (args.size() == 1 || args[1] == "--help" || args[1] == "-h");
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || overview) {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version" || args[0] == "-V") {
    std::puts("geofig " GEOFIG_VERSION);
    return 0;
  }
  if (help) {
    if (args.size() > 2) {
      std::fprintf(stderr, "geofig help: error: takes one command (geofig help COMMAND)\n");
      return 1;
    }
    return run_command(args[1], {"--help"});
  }
  const int status = run_command(args[0], geofig::cli::Args(args.begin() + 1, args.end()));
  geofig::base::ProcessProfile::get().print(args[0].c_str());  // a command that returns (render exits on its own)
  return status;
}

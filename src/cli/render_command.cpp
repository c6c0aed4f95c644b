#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "base/limits.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/output_files.h"
#include "cli/scene_render.h"
#include "cli/whole_numbers.h"

namespace geofig::cli {

namespace {
constexpr const char* kHelp =
    "usage: geofig render FILE_OR_DIR... [-o|--output DIR|FILE.png|FILE.pdf|FILE.svg] [--format png|pdf|svg]\n"
    "                     [--size WxH] [--dpi N] [--backend osmesa|egl] [--param NAME=VALUE]...\n"
    "\n"
    "Renders each scene into DIR/<scene stem>.png (default figures/), or one scene into FILE.png\n"
    "(another extension, as x.jpg, is refused; a directory's name has none, or ends in /); a\n"
    "directory renders every *.yaml and *.yml in it, in one process; - reads a scene from standard\n"
    "input (into DIR/stdin.png, or FILE.png). --format pdf or svg (or -o FILE.pdf, FILE.svg) writes a vector\n"
    "figure instead: line art as paths with the PNG's hidden lines, labels as outlines, shaded surfaces\n"
    "as an image at the dpi; a comma list (--format pdf,png) writes each, as does a scene's\n"
    "figure: {formats: [pdf, png]}. A scene with bad input is reported as file:line:col: error: …\n"
    "and writes nothing; the others are still rendered. --param fixes a parameter (an animated\n"
    "one too: the frame with that value). Exit 0, 1 (bad input), 2 (environment).\n";
}

std::vector<OptionSpec> render_option_specs() {
  return {{"--output", "-o", "DIR"},
          {"--size", "", "WxH"},
          {"--dpi", "", "N"},
          {"--backend", "", "osmesa|egl"},
          {"--param", "", "NAME=VALUE"}};
}

bool read_render_options(const std::string& command, const Options& given, RenderOptions& o) {
  auto fail = [&](const std::string& message) {
    report_error(command, message);
    return false;
  };
  if (auto v = given.value("--output")) o.out_dir = *v;
  if (auto v = given.value("--size")) {
    const auto wh = parse_whole_pair(*v, 'x');
    const int64_t side = base::kMaxImageSide;
    if (!wh || wh->first < 1 || wh->second < 1 || wh->first > side || wh->second > side) {
      return fail("--size " + *v + " is not WxH with both sides 1 to " + std::to_string(side));
    }
    if (wh->first * wh->second > base::kMaxImagePixels) {
      return fail("--size " + *v + " is over the limit of " + std::to_string(base::kMaxImagePixels) + " pixels (8192x8192)");
    }
    o.size = std::pair{int(wh->first), int(wh->second)};
  }
  if (auto v = given.value("--dpi")) {
    char* end = nullptr;
    const double d = std::strtod(v->c_str(), &end);
    if (v->empty() || *end || !(d >= base::kMinDpi && d <= base::kMaxDpi)) return fail("--dpi " + *v + " is not a number from 10 to 4800");
    o.dpi = d;
  }
  for (const auto& p : given.values("--param")) {
    const auto eq = p.find('=');
    char* end = nullptr;
    const double d = eq == std::string::npos ? 0 : std::strtod(p.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end || eq + 1 == p.size() || !std::isfinite(d)) {
      return fail("--param " + p + " is not NAME=NUMBER");
    }
    o.params[p.substr(0, eq)] = d;
  }
  if (auto v = given.value("--backend")) {
    if (*v == "osmesa") o.backend = render::Backend::osmesa;
    else if (*v == "egl") o.backend = render::Backend::egl;
    else return fail("unknown backend '" + *v + "' (osmesa or egl)");
  }
  return true;
}

std::optional<int> start_rendering_command(const std::string& command, const std::vector<OptionSpec>& specs,
                                           const Args& args, const char* help, size_t min_operands,
                                           size_t max_operands, Options& given, RenderOptions& o) {
  if (const auto r = parse_options(command, specs, args, help, given); r != ParseResult::ok) return exit_status(r);
  if (!read_render_options(command, given, o)) return 1;
  const size_t n = given.operands.size();
  if (n < min_operands || n > max_operands) {
    report_error(command, std::string(max_operands == 1 ? "takes one scene file" : "needs the scenes to work on") +
                              " (geofig " + command + " --help)");
    return 1;
  }
  return std::nullopt;
}

int render_command(const Args& args) {
  Options given;
  RenderOptions o;
  std::vector<OptionSpec> specs = render_option_specs();
  specs.push_back(format_option_spec());
  if (auto done = start_rendering_command("render", specs, args, kHelp, 1, SIZE_MAX, given, o)) return *done;
  if (!read_format_option("render", given, o)) return 1;
  const auto scenes = collect_scenes(given.operands, true);
  if (!scenes) return 1;
  if (!resolve_output("render", scenes->size(), o)) return 1;
  if (scenes->empty()) {
    std::printf("geofig render: no scenes found\n");
    return 0;
  }
  if (!prepare_output_directory("render", o.out_dir)) return 2;
  try {
    const typeset::Typesetter typesetter;
    render::Renderer renderer(o.backend);
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig render: warning: %s\n", w.c_str());
    render::FrameWriter writer;
    int status = 0;
    for (const auto& s : *scenes) {
      switch (render_scene(s, o, renderer, typesetter, writer)) {
        case Outcome::written: break;
        case Outcome::bad_input: status = std::max(status, 1); break;
        case Outcome::environment: status = 2; break;
      }
    }
    writer.finish();
    return status;
  } catch (const std::exception& e) {  // no context, no fonts, unwritable output
    report_error("render", e.what());
    return 2;
  }
}

}  // namespace geofig::cli

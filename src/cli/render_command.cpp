#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "base/limits.h"
#include "base/process_profile.h"
#include "cli/commands.h"
#include "cli/depfile.h"
#include "cli/options.h"
#include "cli/output_files.h"
#include "cli/quick_exit.h"
#include "cli/scene_render.h"
#include "cli/whole_numbers.h"
#include "render/atomic_file.h"
#include "render/context.h"
#include "scene/page_length.h"

namespace geofig::cli {

namespace {
constexpr const char* kRenderHelp =
    "usage: geofig render FILE_OR_DIR... [-o|--output DIR|FILE.png|FILE.pdf|FILE.svg|FILE.pdf_tex]\n"
    "                     [--format png|pdf|svg|pdf_tex] [--vector-labels outlines|text]\n"
    "                     [--size WxH | --width LENGTH] [--dpi N] [--backend osmesa|egl] [--param NAME=VALUE]...\n"
    "                     [--depfile FILE]\n"
    "\n"
    "Renders each scene into DIR/<scene stem>.png (default figures/), or one scene into FILE.png\n"
    "(another extension, as x.jpg, is refused; a directory's name has none, or ends in /); a\n"
    "directory renders every *.yaml and *.yml in it, in one process; - reads a scene from standard\n"
    "input (into DIR/stdin.png, or FILE.png). --format pdf or svg (or -o FILE.pdf, FILE.svg) writes a vector\n"
    "figure instead: line art as paths with the PNG's hidden lines, labels as outlines, shaded surfaces\n"
    "as an image at the dpi; a comma list (--format pdf,png) writes each, as does a scene's\n"
    "figure: {formats: [pdf, png]}. --vector-labels text writes a PDF's or SVG's labels as text in an\n"
    "embedded subset of their fonts (searchable and copyable; the same look) instead of outlines.\n"
    "--format pdf_tex (or -o FILE.pdf_tex) writes FILE.pdf without its labels and FILE.pdf_tex, which\n"
    "LaTeX reads with \\input to set the labels' TeX in the document's own fonts and macros over it\n"
    "(graphicx and xcolor; \\def\\geofigwidth{8cm} first scales the drawing, not the labels); pdf and\n"
    "pdf_tex together are refused (both write FILE.pdf). A scene with bad input is reported as\n"
    "file:line:col: error: … and writes nothing; the others are still rendered. --param fixes a\n"
    "parameter (an animated one too: the frame with that value). --size takes pixels or lengths (12cmx8cm: cm, mm, in, pt, px)\n"
    "at the dpi; --width 12cm (or a4-article, beamer-43, beamer-169: those pages' text widths) makes\n"
    "the figure that wide and as high as its content. --depfile writes, once every figure is written,\n"
    "a make rule per scene: its files, then the scene and every file it loaded (meshes, CSV), for\n"
    "make, Ninja and CMake's DEPFILE (standard input is refused then). A build, figure: {steps: N}, is one\n"
    "PDF of a page per step and DIR/<stem>-<k>.png (or .svg) per step, all with the same box and\n"
    "framing, and the beamer lines that show them are printed. Exit 0, 1 (bad input), 2 (environment).\n";

// One side of --size: whole pixels (1 to the largest target), or a positive
// length with a unit, turned into pixels once the dpi is known.
std::optional<scene::PageLength> size_side(const std::string& text) {
  const auto length = scene::parse_page_length(text, false);
  if (!length || !(length->value > 0)) return std::nullopt;
  if (length->physical) return length;
  const auto suffix = scene::unit_suffix(text);  // 800px: its digits
  const auto px = parse_whole(suffix ? suffix->number : text);
  if (!px || *px < 1 || *px > base::kMaxImageSide) return std::nullopt;
  return scene::PageLength{double(*px), false};
}

// --size WxH: 1600x1200, 12cmx8cm, 800pxx600px; split at the x that leaves a side on either hand.
std::optional<std::pair<scene::PageLength, scene::PageLength>> parse_size_option(const std::string& text) {
  for (size_t x = text.find('x'); x != std::string::npos; x = text.find('x', x + 1)) {
    const auto w = size_side(text.substr(0, x)), h = size_side(text.substr(x + 1));
    if (w && h) return std::pair{*w, *h};
  }
  return std::nullopt;
}
}

std::vector<OptionSpec> render_option_specs() {
  return {{"--output", "-o", "DIR"},
          {"--size", "", "WxH"},
          {"--width", "", "LENGTH"},
          {"--dpi", "", "N"},
          {"--backend", "", "osmesa|egl"},
          {"--param", "", "NAME=VALUE"},
          {"--vector-labels", "", "outlines|text"}};
}

bool read_render_options(const std::string& command, const Options& given, RenderOptions& o) {
  auto fail = [&](const std::string& message) {
    report_error(command, message);
    return false;
  };
  if (auto v = given.value("--output")) o.out_dir = *v;
  if (given.has("--size") && given.has("--width")) return fail("--size and --width both give the figure's width; give one");
  if (auto v = given.value("--size")) {
    const auto size = parse_size_option(*v);
    if (!size) {
      return fail("--size " + *v + " is not WxH, each side pixels (1 to " + std::to_string(base::kMaxImageSide) +
                  ") or a length with a unit (" + scene::kLengthUnitWords + "): 1600x1200, 12cmx8cm");
    }
    if (size->first.physical == size->second.physical && !size->first.physical &&
        size->first.value * size->second.value > double(base::kMaxImagePixels)) {
      return fail("--size " + *v + " is over the limit of " + std::to_string(base::kMaxImagePixels) + " pixels (8192x8192)");
    }
    o.size = RenderOptions::Size{size->first, size->second, false, *v};
  }
  if (auto v = given.value("--width")) {
    const auto width = scene::parse_page_length(*v, true);
    if (!width || !(width->value > 0)) {
      return fail("--width " + *v + " is not a width: pixels, a length with a unit (" + scene::kLengthUnitWords + "), or " +
                  scene::named_width_words());
    }
    o.size = RenderOptions::Size{*width, {}, true, *v};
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
  if (auto v = given.value("--vector-labels")) {
    if (*v == "outlines") o.label_glyphs = vector::LabelGlyphs::outlines;
    else if (*v == "text") o.label_glyphs = vector::LabelGlyphs::text;
    else return fail("--vector-labels " + *v + ": a PDF's or SVG's labels are outlines (the default) or text");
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
  specs.push_back({"--depfile", "", "FILE"});
  if (auto done = start_rendering_command("render", specs, args, kRenderHelp, 1, SIZE_MAX, given, o)) return *done;
  if (!read_format_option("render", given, o)) return 1;
  const auto depfile = given.value("--depfile");
  if (depfile && std::find(given.operands.begin(), given.operands.end(), kStandardInput) != given.operands.end()) {
    report_error("render", "--depfile names the files a figure was made from, and standard input is none; give the scene's file");
    return 1;
  }
  const auto scenes = collect_scenes(given.operands, true);
  if (!scenes) return 1;
  if (!resolve_output("render", scenes->size(), o)) return 1;
  if (scenes->empty()) {
    std::printf("geofig render: no scenes found\n");
    return 0;
  }
  if (!prepare_output_directory("render", o.out_dir)) return 2;
  // Loading GL (LLVM with it) overlaps the fonts and the first scene; once
  // the options and the paths are known good, so that a refused command
  // exits without waiting for it.
  render::start_loading_gl_library(o.backend);
  try {
    base::ProfiledPhase fonts("fonts");
    const typeset::Typesetter typesetter;
    fonts.stop();
    base::ProfiledPhase gl("GL set-up in all");
    render::Renderer renderer(o.backend);
    gl.stop();
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig render: warning: %s\n", w.c_str());
    render::FrameWriter writer;
    int status = 0;
    std::string rules;
    base::ProfiledPhase figures("figures");
    for (const auto& s : *scenes) {
      std::vector<std::string> loaded;
      std::vector<std::filesystem::path> outputs;
      const Outcome outcome = render_scene(s, o, renderer, typesetter, writer, &loaded, &outputs);
      std::vector<std::filesystem::path> inputs{s};
      inputs.insert(inputs.end(), loaded.begin(), loaded.end());
      rules += make_rule(outputs, inputs);
      switch (outcome) {
        case Outcome::written: break;
        case Outcome::bad_input: status = std::max(status, 1); break;
        case Outcome::environment: status = 2; break;
      }
    }
    figures.stop();
    base::ProfiledPhase last_png("waiting for the last PNG");
    writer.finish();
    last_png.stop();
    // Only once every figure is in place: a build that failed re-runs, and finds no stale rule.
    if (depfile && status == 0) render::write_file_atomically(*depfile, std::vector<uint8_t>(rules.begin(), rules.end()));
    exit_without_teardown("render", status);
  } catch (const std::exception& e) {  // no context, no fonts, unwritable output
    report_error("render", e.what());
    return 2;
  }
}

}  // namespace geofig::cli

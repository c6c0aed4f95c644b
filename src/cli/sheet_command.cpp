#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/output_files.h"
#include "figure/label_sheet.h"
#include "figure/primitive_sheet_labels.h"
#include "figure/theme.h"
#include "render/png.h"
#include "render/renderer.h"
#include "scene/output_format.h"
#include "scene/style.h"
#include "typeset/font_choice.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

namespace {
constexpr const char* kSheetHelp =
    "usage: geofig sheet [-o|--output FILE] [--labels] [--font NAME|FILE] [--theme NAME]\n"
    "                   [--backend osmesa|egl]\n"
    "\n"
    "Renders the primitive sheet (strokes, dashes, arrows, points, hidden lines, translucent\n"
    "surfaces, silhouettes) or, with --labels, the label sheet, into FILE\n"
    "(default figures/primitive-sheet.png); FILE.pdf or FILE.svg writes it as a vector figure,\n"
    "a name with no extension a PNG; any other extension is refused. --font sets the labels in\n"
    "a font a scene's style: {font: ...} takes (latin-modern, pagella, termes, bonum, schola,\n"
    "dejavu, sans, or the path of an OpenType math font); --theme recolours it as a scene's\n"
    "style: {theme: ...} does (lecture, dark, print, colorblind).\n";
}  // namespace

int sheet_command(const Args& args) {
  Options given;
  const std::vector<OptionSpec> specs{{"--output", "-o", "FILE"}, {"--labels", "", ""}, {"--font", "", "NAME|FILE"}, {"--theme", "", "NAME"},
                                       {"--backend", "", "osmesa|egl"}};
  if (const auto r = parse_options("sheet", specs, args, kSheetHelp, given); r != ParseResult::ok) return exit_status(r);
  if (!given.operands.empty()) {
    report_error("sheet", "sheet takes no operands; unexpected '" + given.operands[0] + "'");
    return 1;
  }
  const std::string out = given.value("--output").value_or("figures/primitive-sheet.png");
  const bool labels = given.has("--labels");
  render::Backend backend = render::Backend::osmesa;
  if (auto b = given.value("--backend")) {
    if (*b == "osmesa") backend = render::Backend::osmesa;
    else if (*b == "egl") backend = render::Backend::egl;
    else {
      report_error("sheet", "unknown backend '" + *b + "' (osmesa or egl)");
      return 1;
    }
  }
  std::optional<typeset::FontFaces> font;
  if (auto name = given.value("--font")) {
    auto chosen = typeset::choose_font(*name, std::filesystem::current_path());
    if (auto* e = std::get_if<std::string>(&chosen)) {
      report_error("sheet", "--font: " + *e);
      return 1;
    }
    font = std::get<typeset::FontFaces>(std::move(chosen));
  }
  scene::Theme theme = scene::Theme::lecture;
  if (auto name = given.value("--theme")) {
    const auto& names = scene::theme_names();
    const auto it = std::find_if(names.begin(), names.end(), [&](const auto& e) { return e.first == *name; });
    if (it == names.end()) {
      report_error("sheet", "unknown theme '" + *name + "' (lecture, dark, print or colorblind)");
      return 1;
    }
    theme = it->second;
  }
  if (refuse_unknown_format("sheet", out)) return 1;
  if (format_of_file(out) == scene::OutputFormat::pdf_tex) {
    report_error("sheet", "-o " + out + ": a sheet is written as png, pdf or svg");
    return 1;
  }
  if (!prepare_output_directory("sheet", folder_of(out))) return 2;
  try {
    render::Renderer renderer(backend);
    for (const auto& w : renderer.info().warnings) std::fprintf(stderr, "geofig sheet: warning: %s\n", w.c_str());
    const typeset::Typesetter typesetter;
    const typeset::FontFaces* faces = font ? &*font : nullptr;
    auto list = labels ? figure::label_sheet(typesetter, faces) : figure::typeset_primitive_sheet(typesetter, faces);
    figure::apply_theme(theme, list);
    const auto format = format_of_file(out);
    std::vector<std::string> warnings;
    if (format && *format != scene::OutputFormat::png) {
      auto v = vector::render_vector_figure(list, renderer,
                                            *format == scene::OutputFormat::pdf ? vector::Format::pdf : vector::Format::svg);
      warnings = v.warnings;
      render::write_file_atomically(out, v.bytes);
    } else {
      auto result = renderer.render(list);
      warnings = result.warnings;
      render::write_file_atomically(out, render::encode_png(result.image, list.dpi));
    }
    for (const auto& w : warnings) std::fprintf(stderr, "geofig sheet: warning: %s\n", w.c_str());
    std::printf("wrote %s (%s, %s)\n", out.c_str(), render::to_string(backend), renderer.info().renderer.c_str());
  } catch (const std::exception& e) {  // no context, unwritable output, missing fonts
    report_error("sheet", e.what());
    return 2;
  }
  return 0;
}

}  // namespace geofig::cli

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/output_files.h"
#include "figure/label_sheet.h"
#include "figure/primitive_sheet_labels.h"
#include "render/png.h"
#include "render/renderer.h"
#include "scene/output_format.h"
#include "vector/vector_figure.h"

namespace geofig::cli {

namespace {
constexpr const char* kSheetHelp =
    "usage: geofig sheet [-o|--output FILE] [--labels] [--backend osmesa|egl]\n"
    "\n"
    "Renders the primitive sheet (strokes, dashes, arrows, points, hidden lines, translucent\n"
    "surfaces, silhouettes) or, with --labels, the label sheet, into FILE\n"
    "(default figures/primitive-sheet.png); FILE.pdf or FILE.svg writes it as a vector figure,\n"
    "a name with no extension a PNG; any other extension is refused.\n";
}  // namespace

int sheet_command(const Args& args) {
  Options given;
  const std::vector<OptionSpec> specs{{"--output", "-o", "FILE"}, {"--labels", "", ""}, {"--backend", "", "osmesa|egl"}};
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
    const auto list = labels ? figure::label_sheet(typesetter) : figure::typeset_primitive_sheet(typesetter);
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
